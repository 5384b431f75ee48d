taugait_checkpoint: 1
generation: 100
inputs: 5
outputs: 4
config: |
  population_size: 100
  generations: 100
  excess_coefficient: 1
  disjoint_coefficient: 1
  weight_coefficient: 0.4
  distance_weights: sum
  distance_small_genome: 11
  distance_small_weight_adjust: false
  distance_enabled_only: false
  compatibility_threshold: 6
  target_species: 0
  threshold_step: 0.3
  threshold_min: 0.3
  selection: species
  survival_threshold: 0.2
  species_elitism: 1
  elitism_min_species_size: 6
  stagnation_generations: 15
  mutation_only_fraction: 0.25
  interspecies_mating: 0.001
  crossover_rule: fitter
  crossover_weight_mutation: true
  disabled_gene_inherit_disabled: 0.75
  weight_mutation: gaussian
  weight_mutation_genome_rate: 1
  weight_mutation_connection_rate: 0.3
  perturb_power: 0.5
  reset_rate: 0.1
  blend_keep: 0.8
  weight_limit: 8
  init_range: 1
  add_node_small: 8e-04
  add_node_large: 6e-04
  add_connection_small: 8e-04
  add_connection_large: 6e-04
  large_genome_connections: 10
  max_nodes: 256
  max_connections: 2048
  toggle_enable_rate: 0
  activations: [gaussian, sigmoid, sine, cosine, identity]
  activation_mutation_rate: 0.1
  activation_scope: all
  input_activation: sigmoid
  output_activation: sigmoid

rng: 7434342060607926389 14260263028897687474 776450459832859508 3829980843886896869 985866869801956742 16797085467504719241 8201001926087810964 9783883413076951614 15528359228670534477 17187543396510052642 17809249503970448937 7476886351663555512 6345558185167823885 14668899235866975977 4017883138684986466 10836999973741233383 16483611417808081687 16143798937848953176 13147616701234414839 13410010339597301157 1828831377564490218 12992771569077225239 9773218994981445856 12756118743152872359 5209653484161043182 3235241849030203775 4636727344090908315 8584268883696571537 9039513494566968970 16477537814310036863 12911592394544541558 13732161742284088553 3731547226423577670 10515305728329395168 16731828345280339470 2975999564779642861 2485933116772276852 6830852365536155741 1423362095925191901 4212957223848425676 5311912710210112087 15638370274682885900 16617380261084167136 14948135444326120113 13752714064586675708 4368106550985164801 18378930589772093302 2657869241034282633 9360931728284205525 12899294361282323892 12911720052072059670 15950828715426120940 4425027412231798421 14945057523417507279 10221946704943012047 11997545490121683540 18211165718277617141 5057125656187446369 2176675997456738659 658901992468693644 7637555939529522730 182731877462091743 1209035825461410027 9956037994594996003 1958431211995753183 11192597251715169080 16952880918823328171 3340287802577244210 9043819116649113846 3835578203601421165 4105304409844762685 12435339505507202289 404290337722558012 7137012892808775621 3636613270442338028 14933001797901194436 177163299887915902 960292402213414294 5520884801761739331 9428410591990185911 17629443558560087114 4306522132899489931 4036706142745084442 13598848255019887988 10051270671591525775 11218014268211592903 5366782803911405436 12795264256704777862 17222663767363450082 12988216017551026198 1481507037529956814 15573095823030614403 1649442369255745054 444657613576315342 15876973801769055528 6159688557360501405 6962636467603283106 12044034888894673080 5904975541495710935 17601516598002508539 2320710209359241877 7623706093858938362 1394536480580779064 5593563927276583289 12162060436154340965 9191923980038946047 16474757746311008476 7177670530120219821 14586586384522655289 16167871901925965923 18315285844115413798 6586485634002007721 17195374420525716601 5922121527132123665 15068909022603775767 1803459666857035265 3217807208305172236 16735249640614561678 11696689245127702963 10348592144818507143 11885275027094792430 83552609801350265 6517492745714946301 17109425677686466078 16658436585048434183 18275247809902569890 5527609744914290286 6930681956583961798 6811966957275403055 13006021364282436535 11783269655679248281 15673577899867798460 3194929157634210361 4961222371700672473 10317086249196986238 16355866481300439841 2698326524850174384 9241227957375993514 3526044630093929747 15872813317754755198 16084235877066023575 8776913130928698789 5841597993342197920 15010744077860848952 2364326969741280137 4779227730561403682 18305472389550471544 877668755996878852 6499169366051381550 16288209571935195325 4885906492646567188 4522189895927853932 6254064633255167521 7400390713620255198 1508510014268830772 9330033045995271816 9931716122327545214 15196187335682719111 863329462739291049 13656476323973720647 1987530738432066388 317612072340836525 4357232728737397278 14633155812360700764 2084767967115523434 14056886760681005883 10286224609221425365 675039173641059882 18037823978758005099 16786099320482099889 12984751553038176896 17270624734802958921 10393673086977375789 18276567539581606083 3298659343943031018 16953041998483542279 497073243530018125 8296996406850737939 17940334753774748205 5108538410004030069 17290394660088742067 5853628503875817043 9839415084525446511 10883150216852775926 10757581949538475759 6329521426406715889 8811428754992839080 6668783356910242121 704405556407900016 3793380475619493920 7389245416170861392 14410193737186035343 60697383642382756 9908569800609825740 1327531230005506892 17383706782920527168 16273299342010531880 16558556029038068829 733502708198617792 9958853561698714297 14058460306551007452 2725034235021959466 9432201852832228949 1328792369886393238 4817992043634464556 10003391420116328234 16344124062126559186 16798112855952557165 15899842999893199168 14088772878389282922 3024447250039499606 12040061534420975442 471623676415620312 15805705340145722219 3193860987424506395 17495944267756231512 3141468853047511464 14117232084868007530 12429836623652943214 13863607248930610611 16584100109279172703 11140004541438529929 8020742960519856484 6648706779015515932 8256734446586384921 14402512394765062290 17173839603302646390 9471391048955890708 11214504224657101359 6518668836905713588 15940299536302773247 5952398611348742833 16175936289233193064 9879251657074756242 9747683865805918923 7697375610000553917 6165415821661928460 2112685710960087966 7531989694614550920 5360550367494866247 6423925588071718393 10631909747518531246 11585139183009350182 7131403196199091034 8968561408473746955 16211288195781729388 10059612751639946109 8919812703272355306 1133033787636334106 12133500762878907630 13460804123589714064 11976842126387169472 18200112603416272640 13633858185339743014 705724639250696678 3642747507222342718 1897047224222368137 16697119797668429853 2437325439859208642 17589975666927753313 14680622746621368604 15939233793917583505 14155245330704652490 6449399206013269033 1169340283619666321 8414289476020455410 9689748036577298428 12066425007434915294 3113397294972767973 12194567414413387275 1161288726395939762 7941720516526218419 11307823617738131499 17499669720186385161 17267811198025323272 3204437321029264510 4006359000192040061 3331708999577419249 2339648036532495011 8414039453943472481 4113436604905227759 18226049381199548887 6764343209359453122 153398607004438039 6180293284204357516 18337627351071095794 11406346378231829909 5026578553828109764 8824025494502937433 4853297281215287399 2304929314273680434 11883954077117768819 11918389745946968055 17703003380003617024 12676906173788241672 14797396483132548267 6934794060162331116 16968394097684529033 14100291960921277480 15277104789364602208 7867658144202134826 17495947851460127666 7370279447029607748 10650616548113718715 2523266509973877770 380703696117099225 10680795472239088886 8072441616283303626 16452894830210250098 13341967845502625843 3081107790006398904 5495503700580489051 145
next_genome_id: 10100
next_species_id: 152
threshold: 6
innovations:
  next_node: 18
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 15, 32], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 17, 36], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 13, 28], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 8, 29], [14, 7, 31], [15, 7, 33], [16, 5, 35], [17, 7, 37]]
  splits: [[0, 5, 16], [0, 7, 15], [1, 6, 10], [1, 7, 17], [2, 7, 12], [3, 7, 14], [3, 8, 13], [4, 5, 11], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8311153848547238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0468282176215666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12336002748834018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.626042023106852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5567497872273561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781838295670287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2085987081753435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1737418229550035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5455489591140186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16375292319837242, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2756684630924247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11221406841661744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8825478036965846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09742788765158561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.256478119623824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1806353672837742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2858994725130528, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0468282176215666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15331840431379984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5378865562291384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3875665770692713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14043139694433499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7647042586793673, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07401702417085075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9918774484639632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33502177295287316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5858656189094349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0468282176215666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9416617033278963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1391676755423847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7662008636145397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5681068818753301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781838295670287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9301015503540078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1737418229550035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5455489591140186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18413117817628746, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2868109184137027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9363885168876025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7662008636145397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6660426519151567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1761679943982413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781838295670287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1806353672837742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8080791253987459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8000728380215167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44114789563501855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4870456899027531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8824946392183105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4921216250661657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0162813392344159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2669893075691859, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5818898983882015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5378865562291384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31484948993479855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3516199202118013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6814700138226457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8923342293005407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9983993294324472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6137611811907553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3279772266062063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9086868554689747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33502177295287316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5858656189094349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8770031307692758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.527044412939978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.39589371611937324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16375292319837242, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1518972638151617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6521714981025162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08689077692634156, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9608827156913026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1544947119159694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0931934533404899, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22366779899264524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41565280618634914, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9416617033278963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3478762139047227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7662008636145397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.394055276185032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.964880455209583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8616631126608691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2727372314507073, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.40033968356745364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5455489591140186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4089685033408669, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9160252714893398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7290195459348574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8825478036965846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4876356234721526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781838295670287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1806353672837742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2875150072158136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1737418229550035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48673919615006017, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4167587006615467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1711266718669808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.927025621452064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02603164308216771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.964880455209583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5481475612923827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5975945483731886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1689401495537236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5058734823256235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4576430907865072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35814643115122424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15331840431379984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5378865562291384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0789686807672011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.106812953448899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6422392202000664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3473687269326795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29830861271293796, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2315853234045238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33502177295287316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5858656189094349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8770031307692758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8369126162453944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5136253405823568, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9168321858048778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7795822489685147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7662008636145397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.964880455209583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2781838295670287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45539136972843774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1737418229550035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2728625155405856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1481942739539126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16375292319837242, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.113460178354583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5378865562291384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8584420287355354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.058880068970549204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9213562384507521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3279772266062063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2315853234045238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4582875123200463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29840818746945846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8770031307692758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0328584555222706, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9416617033278963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6660426519151567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8274451309160589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09742788765158561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7371943141784991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3510095691316287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9434353259808346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0885900619826806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1737418229550035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2139504293834021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1709269855524183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7239620760596222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3218711535462376, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1410231352639979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8825478036965846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2116747679631141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6310770818179197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1806353672837742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9434353259808346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44114789563501855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8311153848547238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.009859799092406751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7191505459865206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48673919615006017, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9416617033278963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7662008636145397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9295864131542753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8941768083929194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12168597638845124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10071746674115373, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.964374056938414, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9151479924469894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16375292319837242, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020404111587015883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1535597333803767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.953630696874651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46263639158510217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7839247635608046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.048255362098085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28066924505167196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.47222045637041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.393264538731476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.805293730528015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.82127469334329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7179076916138979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.661275456786363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5448069353720264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8780373304477442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2900596364242501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7582943595931795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6993499901035116, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3215380303357481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04899680195203382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.600123291782112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46263639158510217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7839247635608046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5459570303543835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6461359812362208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.331922861335344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.805293730528015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1137097736558603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8798457262015299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.661275456786363, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1087149725605596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2900596364242501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5309839214966691, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4441357551986551, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2572507691271325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3251811686002717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.953630696874651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08616766762711092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3468213194371694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2665168009065797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5379219206605901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8075361332943687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.70668847911652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8895802468530032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8732940494214546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40909173900975204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9349650048822787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9051943914766977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5701463053389535, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22987610507674502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40474048148561287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1586540779543075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5260899701629824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.096771208638951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.953630696874651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.803752368772554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8207981039678285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2665168009065797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5057497690910606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8075361332943687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.70668847911652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7245213184194331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8292862596458138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0158557298374367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34557360729665204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9051943914766977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8983050005813595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2757877827308863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5337321461175524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1139216046132907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.953630696874651, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0318660693992467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8207981039678285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5336578216181302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28066924505167196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8075361332943687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.70668847911652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.323062868810871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7179076916138979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5978300756423491, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8780373304477442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.196999384179867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14928675034252079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.396480757219869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8170423286891461, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1540208752110805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2665168009065797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5057497690910606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22068488313147405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.06728855832447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.323062868810871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8292862596458138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.318341162378607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9051943914766977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8983050005813595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5975404943452374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4513499346852081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4367664492590904, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020404111587015883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43849419575630627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6133688314758956, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9271182058613802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.813462030116784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05748445391185264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2605893507721344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.0137363627696265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7457344736747906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.82127469334329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7179076916138979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0108725198173465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6364991316216222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6174439706147369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7582943595931795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6993499901035116, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.015282026508521618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.526415752001729, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46263639158510217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9590673303936013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3854806657230513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08002215986406314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.063699334732961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.236068467103715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8895802468530032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6325402192002068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.00408156221391983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0268573386188977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30069734329649966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1139472487111541, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005649954076229036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9843106411498328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.096771208638951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8586054977460944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2468016705253533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8207981039678285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8498613545466911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5379219206605901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8075361332943687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.920403779559711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8895802468530032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8732940494214546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.703848532635628, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6405827935185567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8983050005813595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13977611689095062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26983771868355794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.600123291782112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46263639158510217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9750479362943745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9203466850633009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06575828413960472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2071784010427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9424336492821155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5817486359140638, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8732940494214546, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40909173900975204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4779048757348885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06323947981376943, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6115311965122369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2152121013473673, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.452866743382195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1886269270335124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08607575304394094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4246250313264577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05748445391185264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.018736468550735325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.267039377033865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7953622487922853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.323062868810871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8292862596458138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0093041034530437, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6364991316216222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6261080947908632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.240325905818158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8415417940855584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039152120272188, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13977611689095062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26983771868355794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.600123291782112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1824974444544375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3468213194371694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8498613545466911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0728229131212847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.50781245200629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.920403779559711, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8895802468530032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0789264352654111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.40909173900975204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6405827935185567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6958091244032687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0658747753043526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5540373411489794, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23344772723214063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9052306467730551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8639435321294875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46263639158510217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.813462030116784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05748445391185264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2605893507721344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9802135585585203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1048937767376934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.323062868810871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8228357026225261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1020952815303835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5448069353720264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6364991316216222, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.515145173610416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29882638665694394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3358717171230168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.566999605481387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8469450353368446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0699191530556881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43571656524722735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390699627318575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6163974091652866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7101482525930489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5396069385928026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1850059631758385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3181618581898218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3904757489285162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2039482399751896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5638148938847651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8675228017341847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6646071217746835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11677021189235381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8713300800686199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4316743000462133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.260895714232904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.4066642888549032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7615937302001491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1225535064365653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5478262402556529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08589151718706625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0114459601298225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3580357875713693, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5638148938847651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.472273040411349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6646071217746835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3792007087537796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4074971270676997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.260895714232904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.013672062495052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3354028407094807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.325475684873447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5478262402556529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0027103985625716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9667198441376414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8745454732506638, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.86929806045499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7438513092424348, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07414276019163735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24008110422821963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06399575473288133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6945249893175188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.558979251403868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1563674427995645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1387972775155437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7615937302001491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5756244169875571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1225535064365653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9624135772820115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2604817095860459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08589151718706625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5666650189316996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3580357875713693, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.566999605481387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.830309642356425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8469450353368446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0699191530556881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5258122235586734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390699627318575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.48494712866409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6163974091652866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7101482525930489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5396069385928026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9090227641770965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4624124446820037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4960331251182857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3904757489285162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2039482399751896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3931185758576373, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954757968596495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3060739518890125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4771931886989054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2691140696639408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43571656524722735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390699627318575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3160362459163606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3824009007332072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6610158612394965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7101482525930489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7653801113964248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5427410658979706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5993013602888377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2886234836153171, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9612111274041044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9044818346207826, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5638148938847651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.895190686359242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9383523242309495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6646071217746835, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2245159309102338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.558979251403868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7226285654165636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.632140068535966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7615937302001491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5756244169875571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2799735698507815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5478262402556529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08589151718706625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2568231168691137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3909152032051382, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.566999605481387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9383523242309495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8526713172970406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17913902994674624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390699627318575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8376743251982517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.260895714232904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2002464062914866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4656570788743424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.535154600733882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2308232674616546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5478262402556529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3904757489285162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2039482399751896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.566999605481387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8469450353368446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35717915593677785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7125068389899959, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6390699627318575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6163974091652866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7101482525930489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5396069385928026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1850059631758385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.010845516284029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9569450532996288, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3181618581898218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3904757489285162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2039482399751896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9383523242309495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3655483713771791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43571656524722735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4316743000462133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.260895714232904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.8469797716844982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7101482525930489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.378306602296236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2098803282411437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1837391307245313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3904757489285162, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0114459601298225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6181994728171296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6905501512185181, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8675228017341847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08663045448316575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11677021189235381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8203380788125786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.558979251403868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7226285654165636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.013672062495052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7615937302001491, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5756244169875571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1225535064365653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9624135772820115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9929156233876975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2604817095860459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38000107259352334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2568231168691137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0976959000818476, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7919592819863849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4110459385702967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6643918113137048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3419043778891684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29789081816121654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.32046498552068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3519891052594726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4580009121302089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9738028793483977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6643918113137048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9249137525321378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3419043778891684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09867488188526541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40821988291303835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05360224686185269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4693326086356274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3954409012529765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1423384809044339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2608679002832064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6647488546302258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.921780855717028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2107912798732765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29023411275699573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5964721701842803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9903931745891936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44919745196786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.690142727122736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2703344266296207, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7484057880721633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9909312233734161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7754543097560217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.146646742538393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0481673897163122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.650505397080002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09867488188526541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6577312002656888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05360224686185269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7919592819863849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1423384809044339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1389552933979163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2608679002832064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5493591577298305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5680581747202593, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9707688894408673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4878462247620057, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.037505512990752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.015835725448529292, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.690142727122736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9442507886754088, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.268731000424473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7037797044490222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3728464170175666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803674328559405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1510501500606105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3830356396610881, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0481673897163122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18866859847561246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27276148856518684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9201240076729001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3954409012529765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40289647432017384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803674328559405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29023411275699573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7840377940298595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7294492609728276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9384321860309379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.690142727122736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14168860025238306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803674328559405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.59878614756623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0481673897163122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.326260085210915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09867488188526541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2850567891891658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17835906923280448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35595359571782015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3954409012529765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1423384809044339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6682787639206402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8483428725975413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803674328559405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29023411275699573, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06092136821644123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2969727360868153, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09867488188526541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44919745196786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05360224686185269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6301636735355132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7919592819863849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1423384809044339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8034221868820726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6066366161434816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.581062611358542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9829204491923242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6643918113137048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.881992520207022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2772540778049417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26493627543450743, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5167008192512097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43754063614218347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1554762248099886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.250099141028944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2803674328559405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5148010883716023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0481673897163122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.4504348985908586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3413518039090777, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3564382464866818, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05360224686185269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6875362244231132, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0190106098603393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7919592819863849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.753173630322686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5427649946377215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7140333688320308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6643918113137048, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3419043778891684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29026679180827897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12638856757117445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5682440728025897, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8049185431046431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.726314823761212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4110459385702967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4524811230677812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9902238382261962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3419043778891684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08207150268958413, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0519060637484114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7919592819863849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.675699236573269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2114918185501393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6204761847245549, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6562785384999565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4810016588818808, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3419043778891684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3744397302360927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.29789081816121654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5593485325622751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9780464327738612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.411209253977748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.110306247945607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5485358738026407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.82836910900029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2608679002832064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6737271982007125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5493591577298305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41976278674524037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5851733071880543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7680110344322616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4415901353737848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.881992520207022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.037505512990752, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09867488188526541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44919745196786415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.690142727122736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2703344266296207, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8493792201249062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32591947090990103, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5863999399009034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6178767415353918, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.674744703673423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5848148910210529, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5220896663341335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22307717872381352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3124730605864108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6315544024816502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9912472779018655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2769701516508065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3751806710329751, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41875917839476307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0787163979851292, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.071424919208636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01628681583981939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4841762983661461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0104202559785866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3529468310713025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2882646439777925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2565894309080692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4355376113081737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37430702714329256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8493792201249062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7443481648060715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3246311796494235, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5271861227659347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7483159192564788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9295838295740108, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.018990655942732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1949373290861711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5507609328303602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32591947090990103, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2278401484780337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5325065209256389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7370771762270594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24698899866260482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.868635144191471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.855907635888959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05471314135455407, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5863999399009034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1570764057034433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.674744703673423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621800255671816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6315544024816502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5371594302226659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8389289276181648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3158136852512279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41875917839476307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2166345356930117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35487148399467894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621800255671816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8493792201249062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7392293737600543, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32591947090990103, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.674744703673423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621800255671816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04482029462769044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.21934707161592776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3529468310713025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.149561225172087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5925096405894488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41875917839476307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17005577753602652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01628681583981939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04482029462769044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7597816302037581, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3529468310713025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.149561225172087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7835029092633699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10277455475652397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01628681583981939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04482029462769044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3865605424938796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.291604509396044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.033145671935966625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3529468310713025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.149561225172087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7835029092633699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5772472595109397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6250415462576855, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.481359039163103, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7716932967982887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5879470053123592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.149561225172087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07405693885855055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32591947090990103, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.674744703673423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04482029462769044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7800525398349154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5871453591265048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9234102083937448, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9139469547040606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6568345959983499, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.007657523769265873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.888983485166655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30597403281360613, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4160611033011827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8493792201249062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19918530954021285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7727596275853852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.388003996678575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.494154100564994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.611014271098432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11146805746281147, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5863999399009034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1868382118166902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -5.1676665834537205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8493792201249062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9043512816713158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.7147690184026914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.087415449592602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7958636714067634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5453915313294576, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2028385015261631, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5151260925550794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1419233174968417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32591947090990103, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2221640135305827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2380154317446146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.387222286509494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11621800255671816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9575516073101106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7102372620854753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.006937132922642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6315544024816502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.73837453527368, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8389289276181648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3158136852512279, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8687572686677498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4938873053882712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.030658470829698817, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5644927816543348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9093960577623044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2913406226946449, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9770326108348775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2675246674085061, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.9578049688429653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5470625962429985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10062356903108804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27813213262333997, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46104267400441334, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7946515528467621, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24749792785030927, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4951896183065936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6684781621677396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5644927816543348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42832690592523703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1496537303949572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4967596409078335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6624147110333598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09861355956301066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6064637132011141, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5644927816543348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7433777013818947, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0266737489969042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.38781640420105257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3148257518811255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.165469956795078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2682273504828898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5047395353936901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2845368862512917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13787829463142726, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6456718387328917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.745859607142096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4720753833114209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.77688610523967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5491201242692989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.466467624819792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.244647092181788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5856176658086066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.2748198168897105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7025406157599314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2187702190686809, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5491201242692989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.817937699168595, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1691319115304735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.217407223405682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5644927816543348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.421719634385659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5055202609475106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5369943265210577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.324981187734001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5014646260098563, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.277526431476234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24261730218519978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.058818007165323906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4050551601232073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33528861690145495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2886117731989777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9741507593974155, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1471415703825154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5491201242692989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7273973851720144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2133174172871675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.672186923366549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.91451264616142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7537866256217168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5632574827108132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8687208241574959, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8561976508042823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6420874115398542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4784777595300103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6396600766544593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2891552862513003, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.044746752759974785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.970871360067527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5636305424826602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9562445838625733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8640584109265237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3842732550143959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03520261955209558, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6068165138386723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4052735886029057, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8300499429382004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.836369303631893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4932233258092563, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.197293146200586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6331451414811287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17486454512618987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5300593536775335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3259751168035407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48266276836321337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25360261379702476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8421886564785956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06336876676871978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4271285315605047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8987986130645865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6431759683621325, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.618595800720586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2901179587061653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.628935915083908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09131258789060559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6476350692219647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0989615295622714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9666725348156056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5352391864835302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24194274801723498, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6255879147853753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04570966923350417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3627645814706355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17635849808460638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1354317312719625, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012182959284827266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2926278642342392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3505220343029373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6911332360491428, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5490919422827734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8111754034165108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6759195005070222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.772127318152302, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3088891650347518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.890788954147609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07568265560485565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9076499138462024, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28475322292459093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1119422580790117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0004936863705498062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7268704071383643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46352976169010174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8546246121918795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7360932071171707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4746793731323704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2845855976865068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005088179641190127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1551264280369264, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20927164563985856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.417402326489177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6565300938424501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.860244324774854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5583984344474024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47569504601950685, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2160576496258992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8193574894663858, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37878081326602553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.8068058245032206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.155395076026361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1565147607664914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1422280078991176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4069787844304895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6137230686875497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4627352524725912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7335772274148378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1633379191047566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1569035709430581, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8922662270846804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4823746264900982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8964885545896185, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2756875116049451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.338601292473524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9706040058796481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12135456412071981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5711874330285046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0372411393201495, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7384071711793482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8689264624057684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8396544100230074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3556819660620953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0957907273787426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2853261655433871, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.190174851045951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7768111864876177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1672036347909699, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.320353958098052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4543635434941593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9494842741208653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6343633353840937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17321411618322805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6211168499697872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9752542042814285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3277820459944286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0295420936087327, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44742156516293086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49240140848100067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7256799553500692, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28349652894387334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9247675295196696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09595778719451076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8784273324302634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4529065878000454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3280793069577317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03947074394480943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.31250822593891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08532671194443234, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6639635200682474, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4077533410479754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.65461450943007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3994950102161952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5557186381929967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.349133469410932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20161188392130636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40997542070454795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.317947429217388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.48490783429726647, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6650609912619054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6170367809900899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7632840991516834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12079320145585233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.263211257514432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45538661096861976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2047094983309345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14957309260650278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1072321860865713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3714250840607254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.9897921219078167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3769070600225377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4574249955784879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8792517699569552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41830560726215543, enabled: true}
species:
  - id: 86
    best_fitness: 2.3756494852078553
    last_improved: 71
    created: 58
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.15331840431379984, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5378865562291384, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.31484948993479855, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3516199202118013, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6422392202000664, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3279772266062063, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2315853234045238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0441919955962211, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.33502177295287316, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5858656189094349, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8770031307692758, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8369126162453944, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.16375292319837242, enabled: true}
  - id: 137
    best_fitness: 1.6898265817498626
    last_improved: 88
    created: 87
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13977611689095062, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.26983771868355794, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.600123291782112, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9232450302801706, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.3468213194371694, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8498613545466911, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5379219206605901, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8746363116064999, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.331922861335344, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.920403779559711, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8895802468530032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8732940494214546, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.40909173900975204, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6254015044594483, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6405827935185567, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5701463053389535, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0658747753043526, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7866537584602704, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9654605775814002, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8207526543072866, enabled: true}
  - id: 140
    best_fitness: 1.6898265817498626
    last_improved: 92
    created: 89
    members: [10031, 10033, 10035, 10036, 10040]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5647124385964197, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1821399189955044, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9383523242309495, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08663045448316575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.11677021189235381, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.398517567923591, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.188432144505659, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.013672062495052, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.25631922007558783, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1225535064365653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5949047220405377, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2604817095860459, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1864871279216494, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9178248092275008, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3580357875713693, enabled: true}
  - id: 141
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 91
    members: [10041, 10042, 10043, 10044, 10045, 10046, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9969
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20803716274352446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.001184723649626268, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -5.235673107775248, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.399484821983367, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.0278362471458617, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7032429469140538, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7499859744540549, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6999714129228728, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6643918113137048, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8680752304690934, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8592828457817522, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.881992520207022, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.037505512990752, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.29789081816121654, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.690142727122736, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0902623179880517, enabled: true}
  - id: 145
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 98
    members: [10038, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070]
    representative:
      id: 9985
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.420687980965482, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8411841702029657, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6291567354583378, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7303633607767572, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.4853747223008766, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1460355462548444, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6282267104911063, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3834872475207067, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0794254684706972, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5020258867060856, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5304346028184176, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.14239957716655988, enabled: true}
  - id: 148
    best_fitness: 0.9604669911875287
    last_improved: 99
    created: 99
    members: [10030, 10034, 10037, 10039, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.566999605481387, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.106639123812797, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.741677599562863, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3206488303798931, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.30070039849793184, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6864226354751781, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.3176442075604395, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6225930720208481, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9140572400609004, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10097802798890498, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.912684683978263, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7229750199013147, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0671092298365212, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7583310715083074, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.465322413632339, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.31197560821753423, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.019747864187606767, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2694327920866869, enabled: true}
  - id: 149
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 99
    members: [10093]
    representative:
      id: 9979
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20803716274352446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08092778184666516, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.124113952739081, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2124259504048635, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2150464875547886, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.0278362471458617, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.31081786837049885, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6737271982007125, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.690424605510069, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8010901873590265, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8766491812243365, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.02585427248590022, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8592828457817522, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.0819755415419667, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0576182366986293, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.037505512990752, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.22438687851171726, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.11478946970027126, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.11872094430527813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2703344266296207, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10047, 10048]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9509494230572118, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7469204917262404, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.276825942614094, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.23837709872176682, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2274307731082899, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.1700679223209582, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7900593612436343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6737271982007125, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.3784709224227787, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.263216953004404, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6487404317680556, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4307852922340514, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.799567925078307, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.16924555640332106, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8805264529611493, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.240264357235198, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6129750457058022, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21426906157704062, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2209210149957996, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4849955237656347, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10032]
    representative:
      id: 10032
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5020038356286496, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5638148938847651, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.63834991370372, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.472273040411349, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6646071217746835, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2245159309102338, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3792007087537796, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.4074971270676997, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.260895714232904, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.013672062495052, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6163381516946744, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5668713160314403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3354028407094807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.325475684873447, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1062005620394202, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2852759354741057, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5478262402556529, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0027103985625716, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9667198441376414, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8745454732506638, enabled: true}
champion:
  fitness: 2.3756494852078553
  generation: 71
  genome:
    id: 7110
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8311153848547238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0468282176215666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
history:
  - [0, 0.5571658824827121, 0.034328723860496506, 0.1254587060612695, 0, 83, 4, 6, 20, 0]
  - [1, 0.6209034401648218, 0.08160235545078472, 0.18854114387738236, 0, 159, 6, 6, 20, 0]
  - [2, 1.6898265817498626, 0.17172143206260365, 0.27838509832353703, 0, 243, 5, 6, 20, 0]
  - [3, 1.6898265817498626, 0.22673794640655803, 0.3204774423548958, 0, 338, 2, 6, 20, 0]
  - [4, 1.6898265817498626, 0.39673888740365676, 0.4260928300010716, 0, 400, 3, 6, 20, 0]
  - [5, 1.6898265817498626, 0.5738918819386274, 0.4753075481243487, 0, 500, 3, 6, 20, 0]
  - [6, 1.6898265817498626, 0.5990544711001258, 0.49344669594201457, 0, 600, 3, 6, 20, 0]
  - [7, 1.6898265817498626, 0.6363275729519515, 0.5267020304219494, 0, 700, 4, 6, 20, 0]
  - [8, 1.6898265817498626, 0.6573875300972267, 0.561047077983973, 0, 800, 4, 6, 20.01, 0.01]
  - [9, 1.6898265817498626, 0.619668678098959, 0.4691586701751963, 0, 900, 5, 6, 20, 0]
  - [10, 1.6898265817498626, 0.5778016367063982, 0.5070296018250704, 0, 1000, 8, 6, 20, 0]
  - [11, 1.6898265817498626, 0.6075859148252395, 0.4761068982946017, 0, 1100, 8, 6, 20, 0]
  - [12, 1.6898265817498626, 0.6948427094898173, 0.5421400562023233, 0, 1200, 11, 6, 20, 0]
  - [13, 1.6898265817498626, 0.6832578045718922, 0.5957789600061024, 0, 1300, 12, 6, 20, 0]
  - [14, 1.6898265817498626, 0.6134333922856904, 0.501505623243059, 0, 1400, 9, 6, 20, 0]
  - [15, 1.6898265817498626, 0.6816709659071385, 0.5600720334728033, 0, 1500, 9, 6, 20, 0]
  - [16, 1.6898265817498626, 0.7512869115956059, 0.5729859130439936, 0, 1600, 11, 6, 20, 0]
  - [17, 1.6898265817498626, 0.7738170321277267, 0.6259172881234388, 0, 1700, 10, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6580165834846483, 0.5529092834966531, 0, 1800, 9, 6, 20, 0]
  - [19, 1.6898265817498626, 0.7449210042292184, 0.6175182774944096, 0, 1900, 9, 6, 20, 0]
  - [20, 1.6898265817498626, 0.69936428298165, 0.5733223638340758, 0, 2000, 9, 6, 20, 0]
  - [21, 1.6898265817498626, 0.7337604674257195, 0.6157462037148246, 0, 2100, 9, 6, 20, 0]
  - [22, 1.6898265817498626, 0.7010405392176441, 0.6191025358683825, 0, 2200, 10, 6, 20, 0]
  - [23, 1.6898265817498626, 0.8401862807830766, 0.6399343728268281, 0, 2300, 9, 6, 20, 0]
  - [24, 1.6898265817498626, 0.7294731678677082, 0.6289566534041298, 0, 2400, 8, 6, 20, 0]
  - [25, 1.6898265817498626, 0.7342872562729927, 0.573017044809572, 0, 2500, 8, 6, 20, 0]
  - [26, 1.6898265817498626, 0.7450822070728688, 0.600641475924755, 0, 2600, 9, 6, 20, 0]
  - [27, 1.6898265817498626, 0.724852890532899, 0.6042535887647126, 0, 2700, 10, 6, 20, 0]
  - [28, 1.6898265817498626, 0.9227447004656981, 0.6403044021118283, 0, 2800, 11, 6, 20, 0]
  - [29, 1.6898265817498626, 0.8422553963641671, 0.6374058880452551, 0, 2900, 9, 6, 20, 0]
  - [30, 1.6898265817498626, 0.8006266787806389, 0.6434521721850137, 0, 3000, 8, 6, 20, 0]
  - [31, 1.6898265817498626, 0.81735425194222, 0.6341132899583809, 0, 3100, 9, 6, 20, 0]
  - [32, 1.6898265817498626, 0.7161458671364698, 0.6232936433413235, 0, 3200, 7, 6, 20, 0]
  - [33, 1.6898265817498626, 0.6664685920046657, 0.5639133522519575, 0, 3300, 9, 6, 20, 0]
  - [34, 1.6898265817498626, 0.7152388499961329, 0.5932065616577911, 0, 3400, 10, 6, 20.01, 0.01]
  - [35, 1.6898265817498626, 0.7209007083639263, 0.6077600016684191, 0, 3500, 8, 6, 20, 0]
  - [36, 1.6898265817498626, 0.6678510453442147, 0.5660351818452815, 0, 3600, 7, 6, 20, 0]
  - [37, 2.2428270027200212, 0.7134806809959238, 0.6356849589807428, 0, 3771, 7, 6, 20, 0]
  - [38, 2.2428270027200212, 0.6715781687346696, 0.5624868202665996, 0, 3800, 6, 6, 20, 0]
  - [39, 2.2428270027200212, 0.6003421707346753, 0.5941564969519918, 0, 3900, 8, 6, 20, 0]
  - [40, 2.2428270027200212, 0.6168407005770624, 0.5688810290931267, 0, 4000, 10, 6, 20, 0]
  - [41, 2.2428270027200212, 0.6026618676937718, 0.49994367059544237, 0, 4100, 9, 6, 20.01, 0.01]
  - [42, 2.2428270027200212, 0.7199540837444749, 0.5766132080491944, 0, 4200, 8, 6, 20, 0]
  - [43, 2.2428270027200212, 0.6465672912250858, 0.5980809298646454, 0, 4300, 8, 6, 20, 0]
  - [44, 2.2428270027200212, 0.7578330529606374, 0.5788499409587933, 0, 4400, 9, 6, 20, 0]
  - [45, 2.2428270027200212, 0.6131657715958753, 0.5673788186087265, 0, 4500, 12, 6, 20, 0]
  - [46, 2.2428270027200212, 0.745265591557898, 0.6267675067558728, 0, 4600, 12, 6, 20, 0]
  - [47, 2.2428270027200212, 0.6288910692503518, 0.61960511781565, 0, 4753, 11, 6, 20, 0]
  - [48, 2.2428270027200212, 0.7347092914829605, 0.5771857961414212, 0, 4800, 13, 6, 20, 0]
  - [49, 2.2428270027200212, 0.7481661491935534, 0.5993254837258227, 0, 4900, 13, 6, 20, 0]
  - [50, 2.2428270027200212, 0.7331322027445372, 0.5784221051083611, 0, 5000, 13, 6, 20, 0]
  - [51, 2.2428270027200212, 0.7463319558544099, 0.6029340831703398, 0, 5100, 10, 6, 20.01, 0.01]
  - [52, 2.2428270027200212, 0.7487948857430154, 0.6158316294151898, 0, 5292, 14, 6, 20, 0]
  - [53, 2.2428270027200212, 0.9266058910787307, 0.6523734191902846, 0, 5393, 13, 6, 20, 0]
  - [54, 2.2428270027200212, 0.8396700821005609, 0.6425529232329152, 0, 5456, 10, 6, 20, 0]
  - [55, 2.2428270027200212, 0.7812581640823231, 0.662334437061894, 0, 5550, 12, 6, 20, 0]
  - [56, 2.2428270027200212, 0.8260983010917019, 0.6392248358277107, 0, 5638, 9, 6, 20, 0]
  - [57, 2.2428270027200212, 0.7389114097034767, 0.6289011031422681, 0, 5757, 9, 6, 20, 0]
  - [58, 2.2428270027200212, 0.8553107398922789, 0.6219071436515611, 0, 5855, 10, 6, 20, 0]
  - [59, 2.2428270027200212, 0.7073010998452653, 0.5930439452785903, 0, 5945, 9, 6, 20, 0]
  - [60, 2.2428270027200212, 0.749787411352301, 0.632534605324495, 0, 6041, 8, 6, 20, 0]
  - [61, 2.2428270027200212, 0.6986870849216819, 0.6128348279962279, 0, 6192, 7, 6, 20, 0]
  - [62, 2.2428270027200212, 0.6188290520765796, 0.5886223247899417, 0, 6266, 8, 6, 20, 0]
  - [63, 2.2428270027200212, 0.7074318487452027, 0.6133251378932011, 0, 6338, 6, 6, 20.01, 0.01]
  - [64, 2.2428270027200212, 0.6641480620583294, 0.6196709402258448, 0, 6466, 5, 6, 20, 0]
  - [65, 2.2428270027200212, 0.6518148481268696, 0.5322577879874472, 0, 6573, 10, 6, 20.01, 0.01]
  - [66, 2.2428270027200212, 0.7746518740261357, 0.6184935069109696, 0, 6624, 11, 6, 20, 0]
  - [67, 2.2428270027200212, 0.5864870915119678, 0.5817528537215606, 0, 6726, 14, 6, 20, 0]
  - [68, 2.2428270027200212, 0.7357656765441886, 0.6573866042092336, 0, 6815, 8, 6, 20, 0]
  - [69, 2.2428270027200212, 0.5626753637530859, 0.6073003270346156, 0, 6938, 9, 6, 20, 0]
  - [70, 2.2428270027200212, 0.6669349561373921, 0.593294317555636, 0, 7012, 6, 6, 20, 0]
  - [71, 2.3756494852078553, 0.7028440720413047, 0.6078882135606333, 0, 7110, 5, 6, 20, 0]
  - [72, 2.3756494852078553, 0.5913794812382523, 0.5766412310690525, 0, 7200, 4, 6, 20, 0]
  - [73, 2.3756494852078553, 0.5602183405605456, 0.5043646207970846, 0, 7300, 6, 6, 20, 0]
  - [74, 2.3756494852078553, 0.6891885159392983, 0.5648884011985578, 0, 7400, 7, 6, 20.01, 0.01]
  - [75, 2.3756494852078553, 0.5794524722226684, 0.5773008054222472, 0, 7500, 7, 6, 20, 0]
  - [76, 2.3756494852078553, 0.6499298458957031, 0.5770109315565698, 0, 7600, 12, 6, 20, 0]
  - [77, 2.3756494852078553, 0.6172829775598146, 0.5887561704025157, 0, 7700, 12, 6, 20, 0]
  - [78, 2.3756494852078553, 0.6188985153529898, 0.6161949794511234, 0, 7800, 13, 6, 20, 0]
  - [79, 2.3756494852078553, 0.7502292075543866, 0.6088832054642668, 0, 7900, 17, 6, 20, 0]
  - [80, 2.3756494852078553, 0.7612758227237609, 0.6155931452609932, 0, 8000, 12, 6, 20, 0]
  - [81, 2.3756494852078553, 0.7574945252415144, 0.671540483103427, 0, 8175, 12, 6, 20, 0]
  - [82, 2.3756494852078553, 0.7560549927548356, 0.664671865044264, 0, 8200, 10, 6, 20, 0]
  - [83, 2.3756494852078553, 0.8442592998193299, 0.6610288013819787, 0, 8300, 8, 6, 20, 0]
  - [84, 2.3756494852078553, 0.7389905457362305, 0.6517500922024625, 0, 8400, 8, 6, 20, 0]
  - [85, 2.3756494852078553, 0.6853462044203212, 0.6573107689028256, 0, 8500, 8, 6, 20, 0]
  - [86, 2.3756494852078553, 0.8551569097217387, 0.7065290213464196, 0, 8600, 10, 6, 20.01, 0.01]
  - [87, 2.3756494852078553, 0.7685274967838498, 0.6615708998633903, 0, 8700, 11, 6, 20, 0]
  - [88, 2.3756494852078553, 0.7259464112918432, 0.6493894244787731, 0, 8800, 10, 6, 20.01, 0.01]
  - [89, 2.3756494852078553, 0.8359462193540892, 0.6790035197727857, 0, 8900, 11, 6, 20, 0]
  - [90, 2.3756494852078553, 0.8526131757238654, 0.6809588641612843, 0, 9000, 10, 6, 20, 0]
  - [91, 2.3756494852078553, 0.7717590875311647, 0.6418129195195551, 0, 9100, 9, 6, 20, 0]
  - [92, 2.3756494852078553, 0.7127564484920101, 0.6663955933086413, 0, 9200, 10, 6, 20, 0]
  - [93, 2.3756494852078553, 0.7913881084610972, 0.6010243132639382, 0, 9300, 9, 6, 20.01, 0.01]
  - [94, 2.3756494852078553, 0.7567656849167541, 0.6340159108382676, 0, 9400, 9, 6, 20, 0]
  - [95, 2.3756494852078553, 0.6935019706365041, 0.5956148139814301, 0, 9500, 9, 6, 20, 0]
  - [96, 2.3756494852078553, 0.7298221873707171, 0.6210543063193422, 0, 9600, 7, 6, 20.01, 0.01]
  - [97, 2.3756494852078553, 0.6469591086872127, 0.6298707022219635, 0, 9700, 5, 6, 20.01, 0.01]
  - [98, 2.3756494852078553, 0.6873337947295911, 0.5973458410727311, 0, 9800, 8, 6, 20, 0]
  - [99, 2.3756494852078553, 0.7331273834545212, 0.5880687691081731, 0, 9900, 8, 6, 20, 0]
# checksum ea58093cc7952f18
