taugait_checkpoint: 1
generation: 99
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

rng: 14852348110974402203 13923253208584701378 11711223901173958101 18085817184699183736 8981512673889108121 5218880883003578090 14742698708155239368 7527283690106962816 13342993188372027117 2636330111895150059 13191430433391485374 2550859540793068186 5793915765235115352 4871132986808366472 6245768704694323923 4257377672770431240 10786983745009923650 2661072357004696655 6003993276204691271 17836030933312654351 13760258105458305424 14966753768041059793 16545690946564896069 17639799687475973023 9174670177037540785 10944646115737329238 39908855761421535 1783810525543290268 112283061222364616 11574493724419641883 12091444273046133925 13406235703417387338 12869845529284018601 16649310772083604322 11140824192489582921 5838268535251713196 5540166935554217166 12038801546588592681 5305234055193582094 969693872828289721 1825504230716275929 11210528283567621442 5956261346621818767 4560479426898653438 16969023517708165954 10317737029739636376 13514138725283799126 16405081962438566576 13896695384563399935 2868629662382853945 209536964493083197 15049447335218601375 6813080134714600783 4812340338503222464 17467244293637954463 15620818258895646547 16444882232438481779 3338044793208296474 7165755338716849472 4576964032275831084 7303419332817019790 17718173318990962944 855680778058209506 9671902616654339532 2343299543295696421 17100460677205724191 14719668707903420271 1881537656657609819 792409604581885914 17723445903277580554 11098692259966093513 5280412489056337562 2651928349315008180 12140473127811853858 5946841941593763085 11815035528166740779 17932245246345255017 122542829749848312 3469350263830627834 4175722514894769849 15261588641468220360 8082655463775539517 15233126926480948862 11040664445704527125 908767561516202899 4215383650074153901 15164000918881018151 13042382714042724869 18143308036069973214 17403430955262006207 4266421292352076647 5094482362229058453 12931397449083472706 9807704335397036365 8851513357757514020 5058739036500563829 9051265887292996537 10146571560140041680 9998303616084564774 14818319946716641714 16193042296786966685 13458792895118084511 12773222817819641919 4363534567172204222 391517585750501821 924084459498621210 10834514328472656116 2686255042192481093 9801139735234957417 11640046875623774006 5724978913151890818 14653300550584711251 13140055454567579859 9430856322380156497 6482039110534970559 11459608989675814511 16309014513055322385 696456758145340932 127062965134555934 3593194601151439878 1090521342324869168 4593326779238864480 3909075911948819247 9766095566355684418 14766314386037229714 15523212736992254279 9345719886658338248 412377462440195033 1487897717708018890 11722804624846082253 7714889930121107965 2486538296189446887 4436197094020559200 17515619427319638645 1674748275263421119 7851972554629406411 9061546382944341235 2948294624772799438 14690512279834434438 776634168732400458 915261700835309439 8656061119072216273 12385000905903594307 5472638095881247597 17445982018124997447 15068239059570921206 6710727305698016752 2278947177840972238 15801731639450610431 1569860830219059427 13129216437656524705 13320028293957546073 2374355655815280577 13909078039623930996 13438585411293769361 17100588780995598530 13283790307268629298 4921540970229409982 12787287625535385440 5178426693318689666 10775609884863491487 14626636104111021730 11985562567281927227 5520466367162109321 14659913775277290196 7133961333360979532 14185736119753165874 6127343923987670342 16704925293855011574 6568018412204552132 6470234652348058810 11585240781170652847 1458071541489250247 11707286665385203642 8248566417740615578 3280636024144260165 16611236137424118767 18256924907776294396 4523022547421470940 7417108408527578445 18376828448313885503 11526075678497886976 5896983453890323400 12425981971695674828 7303618420230904347 6717816195235619746 9326938760432378544 9935109304958954637 231440288935969174 2148531906981162394 8644857601724677885 14135611428414233424 12616745080121244792 8568645867816134247 14746608066936125948 18435115387385676968 5329777734360129616 1440037735231223614 10948168073270992279 14963861561488816015 3343794821660433199 17240086129958207292 6890434178199511857 10270444631863675572 18378029219251409974 309887349792854333 5939186213954243404 4537532169338943997 537457923625179573 1306107171125270461 12638298271203455421 10844045089303257131 5977042591275710838 14379910261651100551 4913941790093386943 3514692117147015836 150216185379956790 223614873110231720 10898954794326246383 13494625417184953208 7404355264888267909 1647142393345099232 7005589984166949655 437418796549010576 14945627274361418631 7708090345280237711 6371135963916105784 10495825482826816832 9385769961787130642 2064174011843202812 17422261687416909401 5021636847825292047 18353356358656692463 8177589458444025540 865860418835182473 18340763888320133242 10550537128489867224 5240476635237301354 12056484364722591526 14808111537942275915 6292339635303380055 3642269878252638685 2323410630966095602 2060483768205985682 11714310254748732982 4400652002864872418 5822774863340753061 8210310406456581955 3949521308134628389 12812108740383347316 12794955134775053173 3324693019503776428 3555244317183789325 1704892682595325285 14192107074379275910 16773764743820371758 11312170809472056994 11157674523885101745 12615127792630705569 1332571200921332804 3569700031510061411 8262403330533918947 15819867202215866209 14659230605518798891 12304285771382232819 11933602130522411008 4498185856995396756 9642550387893333931 11203615605006206904 546793507707083883 9165640384507265110 14217725610488740188 8948484275667500571 15601213505588137339 11727388481278599935 3225942349208132243 9680075036903860535 6951579279509835403 11866233893759106142 18278192220970862348 6361215385849140669 3349296655972582964 16081464379027918484 7445001505922005987 10275742996267583808 3975418601484183414 16109753714520399036 12621435401276421795 5895122792570373526 14586455423088245343 3442194864091441372 7333315136272248874 3916327466401236613 4097339240875707431 12966883895332132144 7096551637284665499 4921538134902862632 713022856883246923 17419694621293316279 13834157821377746947 3683702816723970246 4270926613517158913 17685342776259006370 2260190285564332753 1819026803868524989 441334024218293472 15953145045331086034 507307501228375446 14547708134738083665 15769949578918795300 3770515265066669504 8706926324707139174 264
next_genome_id: 10000
next_species_id: 187
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 13, 28], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 7, 27], [13, 7, 29], [14, 8, 31]]
  splits: [[0, 6, 9], [0, 7, 13], [0, 8, 14], [2, 7, 10], [3, 7, 12], [4, 7, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.134207006958225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.040537865497722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.922792421063067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1682204348167258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3964859623681836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8083085160942779, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.623188222823915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7969754084696625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8110821636763257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6940722974169975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0686760734261325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2143120189466206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7400848548367558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19174146621418325, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2436449536584513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8110821636763257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44922338690911134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7818847877500623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2143120189466206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6091984954351826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.529940118820083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3501109582420767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6120496906071939, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6669812074386807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5723944458422867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44922338690911134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5724876301308206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2143120189466206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7753021882094826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5623636028302301, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8254124403353712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.406566916867698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.893521995302817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0570783191079709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.618099349569184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3691227454538941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8259445753448806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.006135528130342072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1549947042780742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3261216614302431, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1188298961704417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5398986241385062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8711727876794135, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6669812074386807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8110821636763257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0207284194293178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.854403858803587, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2143120189466206, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8483503222732633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0747478369690828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3962174238363447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8254124403353712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2161874848323913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44610820317525035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7818847877500623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5440380293727367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.634091201072248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3611024654444699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2951913618860875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.865052207496685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47071585946078015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.020048710604973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8254124403353712, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.161669078915301, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0689023209332027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6978851287973997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2847961359975797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13605696856560268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5243080364365397, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.509109499203666, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.084536566256682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8155232982321734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5559803669251717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4481925144737007, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656782504260676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2409890396154415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.44230461774027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.75422551542112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29682830983718744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9819436778047153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7595881015500803, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.106254072679309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07709760497064777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09214515612294472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2458818871114166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22544292428666135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656782504260676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.366218013931534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2598328199537195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4912194675417558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3496935816853335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1752155149775723, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1863466315044961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1729620507310305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.106254072679309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2458818871114166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6314538137462569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.119346274168635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9790796740434679, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8311516614439016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9112478482009463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6371447381619624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2530655458985893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4298977176210803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.640719965444963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8056890785779613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.439043581049463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31664242436404666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6736455063429247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3160567264564715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.961601727480794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6587310983149852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.426193523224774, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.106254072679309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8999512601587496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1195718028823984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0398566780156255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2458818871114166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6010713949587263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.736467601575381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.07087642085725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3009646384672404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1544311917846657, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0040445220979277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.646469124643871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.041875168533534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656782504260676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3403310539841073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0287790425707808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.215599217402019, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7939660299381894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.411813822495007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.01892799769201016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6600785602421586, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.106254072679309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.29871023030734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2108654675157844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9715758812448465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7715935130398683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31664242436404666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9581740032067272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5012926890746635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6134600523418654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.903206110601856, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656782504260676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8450754924822388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.165173871366399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7938071533061177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.720180480366901, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5756520954623431, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3407613648225807, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14344340818267332, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0025704853672406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014150218546389814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14827504769633712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.640719965444963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8225843906923997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2428807104253377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2123585486581596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8129512201808413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2493705793138776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18544818897856064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.930682924335834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27209197570887644, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9697131109907703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.640719965444963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4419797596550974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0122434488147825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5299967501206364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8012770524068098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5030589533180666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4994247044361662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2458818871114166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31664242436404666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5413731423547261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11236360403752972, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23784823618422335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.241109849057279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.651572109632286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2123585486581596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24537989364587892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47820641660990093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.51656273970839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1999204535947907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5050850077354223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08449310116921149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4661796268457756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.345313680949431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2474261956473391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.848879490762506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9190838512289581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5085904682499132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3873877747753598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.6331315023267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5768732819593057, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3424045904432089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.927287328423895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3258737053005268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8712037447169434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.520783597505053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5894892761731825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4109415243837542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.537763537587417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8047809749644026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4536807154809006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.530500636830649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1058748122799296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.495696601851459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4994247044361662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2030469777813453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31664242436404666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2451162414488346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.25490515669538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1432521016587016, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.57854336160808, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.440098537384321, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8174246053141196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.157460307346968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2458818871114166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3743855831409446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5802699581132187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3819703715263658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.656782504260676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.241109849057279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5285157183292816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.180421920196403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5383567854551754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1750024542502087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7555602944505915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2688570522468936, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.20477223535538, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08624125805466544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4578340325543966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8616596166382273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4616020097410416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4465857392191115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39892844642649566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.5137345047515156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24771389100152708, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7273342736441781, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4366650725024246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9317807388817904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0646726146947882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5190208286600362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.156753682499047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4475093353781092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30272766668611906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.042615563872906895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688115677947306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.62966455430236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21078021526450463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.17086760062886, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1071582992142806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3550738539641314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9416913751930533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688115677947306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7609219412825642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.591877690361474, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0831331086014855, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.72548310424353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21078021526450463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.17086760062886, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8313232154952739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23366686829600625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0016275878424703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.461718613885607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0842363484097291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4750252854440618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01753890792941526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36630714256348357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.62966455430236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21306163835600753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7761124452132193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.17086760062886, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3403356016789983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.781248684358972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4080043317785997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3899037099543063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6299191480170063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2607188472299178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37084656664042104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7284161208780633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.340004390886132, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3444383871971042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.116947936229309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.248615546656989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6194264014351116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3023262639259627, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.042615563872906895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.343432965343433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5235599071543384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8650542784426601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0603833728252674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.187441591270755, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21078021526450463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.791536557954132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.625050822289926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.91201127397225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8313232154952739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6299191480170063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5888059615038053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9169521243816721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.195421747717683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.79999987540994, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.45877995120469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3668808014484717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3432629650967478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.176492902879501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36767370282854117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7609219412825642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.003735433217146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.687679756185995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0781956469522798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.640067499752448, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.405363847407495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5264254730064084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688115677947306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8737268409876622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7284161208780633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21078021526450463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.45877995120469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.248615546656989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.151204635109837, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5981573904427093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36721734766889214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6715845455263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6400066678979517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3529649481873351, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5888059615038053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8979363315951114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8166741757947429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6354262204720995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3444383871971042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.116947936229309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9133291477179037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.380781360453326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10304848056137228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2389426946973865, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2207475871328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9045014252422228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9917935635427617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6299191480170063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29142738061888157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7284161208780633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.2104092152288874, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3444383871971042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0781956469522798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2207475871328393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.176492902879501, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4895235188623386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4248340411405086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7963358393253075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0603833728252674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.932262929991758, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.003735433217146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06906746731625835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.038275365975389594, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0781956469522798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8274798035125366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12622130211981852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4201105090738855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.276205892954575, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28148332550447197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.1439836844241835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20785453811051635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.010790126962551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8130977168173223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1216118251460667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1495400242777816, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1969680301417713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0074525862868993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6126680511147624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.2352705156457797, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17587237760258945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3431190664691305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4105995674456215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5095916733218397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01956579705209005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7001806831361528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.11792504990658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14173387965059836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2256822089161212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0754341395189697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.20019971655060056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.752922746370452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07580305420152916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43961268620940075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9637826137524057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2560733708465266, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4365213734049156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29250680271088325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4003663317245449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.770535059059596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0273211822498194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.739847451105833, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.971822872568151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.042750582161512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1350591210728715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.503977826120233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2417883843984485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.062910829764255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5953277234075355, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17760172163199855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.962055917804765, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6980011138427649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639963572341041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.184251658244168, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12556653788842936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4003663317245449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0273211822498194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01956579705209005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7085421310916669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9184676515793675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07770686191677995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8507786257705146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.153552091373119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2926085146046309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.062910829764255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12683410860816768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3537160069149503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.962055917804765, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.43210606955771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1597222078078997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.626941792406328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7580766518869853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01956579705209005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42773379857065863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.403872117397344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34812707831419926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.4384856169914695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29247231895575465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0754341395189697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0790204558213945, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.058078189002412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.921570425015579, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.916290597769218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0504498926371773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1283612339248794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5573576130327569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7482564032714754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.557426416025041, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3928407057169947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7074430606240223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.726148567152635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286573167979267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.511262004877028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2211521508906213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.53018831356102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.818486629721511, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8372379626246111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2387890921284319, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8697603676575834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.592862728676907, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8278485316411652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22395007699832667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6056485664310864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1963305842814385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2918645163188575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5055283276481725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.808975502102025, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5511736743965885, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.897904983563713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7424652051296876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1274868544817966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.758488867341861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3668808014484717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.260986237016309, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0661360784204979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07212990131696684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6056485664310864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3904100872427974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5854636655328583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.035805628392439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29950551986240415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.613004704763773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3531451964818846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9316992498729604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07212990131696684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6056485664310864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1963305842814385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5888059615038053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40827462331302944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.415288815606041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3854840952282743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.23101485259253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7424652051296876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3668808014484717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.726148567152635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15543616220774692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07212990131696684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6056485664310864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37758709741335117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.53018831356102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33764783957339883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.70075675705844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0456771174576582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6940538913939003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22245550700694092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.719203783474891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9531824096685955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.461627580558003, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.6441243585484893, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.747407240201369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5815826225028886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4656467884471107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.403598427629114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0275208300157335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5527213825252946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.505557721326803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.5005463706633835, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6803290502232544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4562380908872974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.56767798473855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31392205233289316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4044959376048759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03157598877131962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41357864428336816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47689897597640574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.293225913482778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09299795846901149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.040860016917541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.006486914165402, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33447367928431726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.139223106053871, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8126677050744764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0155974113410484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2050899173413283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0260502011597947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.489520453526001, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31492160798512925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1093157289881814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.38375671733609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8763223668438235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.924168677986761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5238090041457835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2129627534970195, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.393535956436542, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9441582712366837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6670605690464173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9010140608344857, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48066144280415113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0829549650163002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6332432515461687, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9081193925869147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.483356580651363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4046095358929607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.197522625984356, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3895229315343447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.517217388745106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17926034849756073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3687324463083106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.488316783477583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4943685284684456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8466280758280753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3509630603652998, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07111585692183198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8323931973571397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.561108774373377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.911585145604074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2345550346234457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.360962399096151, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17723909920768358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0987014734017988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3607760310974477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7802997704034276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5175490511026731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1576682163405435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32579200724574553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3507291819007394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6498693931613797, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02177675942176438, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.752325010720713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13951810241907742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.77920890785747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.131985144723363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37366537152494905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.435559463418371, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06203003535447171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7598105856742607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4471920703154357, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.131986446307362, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1649848895482817, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24097170536134338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6014402158848715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.56642026463833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43796487859816025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3122607595729866, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8944646404610082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5507494193608091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43378396072356085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.104863085843236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35061109669485413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.644556278603171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6987775707554618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2983741426166282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.039187821627202, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3763486843890952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1926253332745043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2205019350500701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8436607198570762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4979663960812184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8966310847797088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8702315884969162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0224779571951137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6270954158618522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9418981560532955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6445400586544892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5694778004914626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.840260681386942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6401210547153604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6698952427595842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7797129191137115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0433511735785244, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.390466941402205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1225275274334106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.548741966066963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.13079066813354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.393443957008321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15866309425092218, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0968727694614673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2686423063339016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.763434851984478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3403573250327101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.003283823036576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1027191685139135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6165263513362427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1079223095402297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3180439894043723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16694081396840926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5446124520492774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.961252814707498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4951796271593414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.639641338217737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3241538445695673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27027410372571026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5790495354465712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.484505248703263, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48330852528279017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.023061939956813715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.921664762645822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0808310520506486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.484163219768194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5290068810498174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7427713862954768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7465103151119935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8002419966425793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.151843045028244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6254915739872154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8731595054821247, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9197695956999559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.680357584941986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11117723686682165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22870106431011322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3170241022752056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8894525290745996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8096722860926494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0367004158411863, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9785681441905206, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.5520612128801186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1180729549869563, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3724791499834156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0992647209062818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2594778680472982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.465494712699828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7637558650439908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3600005974466434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1662048939131533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.621646856403996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24495660622011872, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.102245671715706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9587138078075681, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6727926346945653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.166418037930056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5513640738733792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6692284754997018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03814878271542943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.021920445759922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9731476528627886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6188317489308464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4213239209445137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24978083717064592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24938880867502466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9074799240126183, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4000071592184, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2756847434945551, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9769777558864512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4405705963372957, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13945187547051807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5856538885992333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7007372463854713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
species:
  - id: 46
    best_fitness: 10
    last_improved: 36
    created: 25
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910]
    representative:
      id: 9809
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3531998258498281, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2449587681141312, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.5530920871094418, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6501755976343249, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.1382038832267396, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 167
    best_fitness: 10
    last_improved: 92
    created: 90
    members: [9912, 9913, 9914, 9915, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9925, 9927, 9928, 9929, 9931, 9932, 9933, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9947, 9948, 9949, 9957]
    representative:
      id: 9860
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.106254072679309, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2716506448590845, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1974370440934508, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.226027101156123, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5415223510095293, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.07252294803274309, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.4305641304462604, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 179
    best_fitness: 8.543453026948509
    last_improved: 98
    created: 96
    members: [9950, 9951, 9952, 9953, 9954, 9955, 9956, 9958]
    representative:
      id: 9870
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.1575780337558097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4003663317245449, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6781382815273587, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.739847451105833, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.971822872568151, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4825698397000868, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1350591210728715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.431101891642429, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.4808190964132812, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8771119975784435, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9711373984669812, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.962055917804765, enabled: true}
  - id: 181
    best_fitness: 4.969841978972315
    last_improved: 98
    created: 97
    members: [9946, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968]
    representative:
      id: 9896
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8911991902539276, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4380690001089395, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7446428802619375, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.466849869338631, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16652957686548953, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5888059615038053, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8554265376608491, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.12860790632614, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2594999977851715, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.620313263895921, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3798045779741104, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.3668808014484717, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 183
    best_fitness: 3.298004249665991
    last_improved: 98
    created: 98
    members: [9911, 9924, 9930, 9934, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9830
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 185
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9916]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 186
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9926]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.23784823618422335, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.241109849057279, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.651572109632286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2123585486581596, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.24537989364587892, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.47820641660990093, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.51656273970839, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.1999204535947907, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
champion:
  fitness: 10
  generation: 8
  genome:
    id: 837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
history:
  - [0, 1.7158645371489387, 0.019725492163839994, 0.17180918489269978, 0, 6, 4, 6, 20, 0]
  - [1, 1.7158645371489387, 0.020831635772363064, 0.1736889281513751, 0, 100, 7, 6, 20, 0]
  - [2, 4.787760034547451, 0.11260343905923265, 0.5896078463066625, 0, 204, 6, 6, 20, 0]
  - [3, 6.260495647215496, 0.23253549554110994, 0.8712287945668437, 0, 308, 2, 6, 20, 0]
  - [4, 6.260495647215496, 0.20784410659487032, 0.8447136320309129, 0, 400, 3, 6, 20, 0]
  - [5, 6.260495647215496, 0.24481795802065456, 0.9191629497429594, 0, 500, 5, 6, 20, 0]
  - [6, 6.260495647215496, 0.18775368440674053, 0.8109368710525598, 0, 600, 7, 6, 20, 0]
  - [7, 6.260495647215496, 0.41832612972777705, 1.1783799278692573, 0, 700, 6, 6, 20, 0]
  - [8, 10, 0.8656711288227548, 2.0648008935077358, 0, 837, 5, 6, 20.01, 0.01]
  - [9, 10, 0.7807744993993804, 1.9539777675744812, 0, 900, 3, 6, 20.09, 0.07]
  - [10, 10, 0.7501750434228547, 2.0126935869686986, 0, 1049, 5, 6, 20, 0]
  - [11, 10, 1.4084213416009612, 2.8663433403955514, 0, 1126, 6, 6, 20, 0]
  - [12, 10, 0.8215821680424078, 2.147212292289097, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 1.0814966515430648, 2.7134393583925647, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.0172267031085156, 2.0502509563559745, 0, 1400, 3, 6, 20, 0]
  - [15, 10, 1.029904991325862, 2.1842083098776053, 0, 1500, 3, 6, 20, 0]
  - [16, 10, 0.9647863631836845, 2.062556406649722, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.9497153109525729, 2.0098861681611218, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 1.0340095941045755, 2.1563479427705357, 0, 1825, 9, 6, 20, 0]
  - [19, 10, 1.7043509628156819, 3.1643467102705, 0, 1930, 9, 6, 20, 0]
  - [20, 10, 1.0746756766817935, 2.646339225047517, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1016615090548085, 2.5272860709676377, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.5469622300581969, 2.9963755423795675, 0, 2200, 4, 6, 20.01, 0.01]
  - [23, 10, 1.5101026192166775, 2.9633831820335628, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 1.054187856516902, 2.268272549266102, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 1.0607420708897137, 2.4898586898915362, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 1.1952815719468228, 2.640538019489402, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 1.3338005056206519, 2.9629614577201613, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.141964519515445, 2.7158146815987187, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 1.60844947081184, 3.21497376377885, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.9725413279331275, 2.5566501586356116, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.2304750787033898, 2.912438247709561, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.2426413734131951, 2.6658354071082937, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 2.1409537414850197, 2.8677016803228317, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.0420296110910754, 3.3412983407685117, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.7674394359254502, 3.114760854528766, 0, 3500, 3, 6, 20, 0]
  - [36, 10, 1.7445284701323738, 2.821455665427379, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.8566524267315807, 3.040564163874993, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.7224483641240391, 2.677513259032888, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.4335948166556989, 2.935511525459372, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 1.4101504020887417, 2.7049826626165476, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.0791014182046665, 3.2226450016600277, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 2.0234973531763654, 3.252389426348878, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.8960468005576916, 3.502072854352267, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.7856204812307228, 3.347664713163757, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 2.5311641382835446, 3.8132725195240824, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.8925004819819398, 3.291517157523974, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 2.210780013805357, 3.6291124619161605, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.3990739206772114, 2.9838081494963404, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.587582569468737, 2.9184310615584135, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 1.387122014340737, 2.860188665450261, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.2050464315759775, 2.738205937847469, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 1.4253549010896647, 2.9472654276358163, 0, 5200, 8, 6, 20.01, 0.01]
  - [53, 10, 1.3542242723897868, 2.627784516781025, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 1.805176389352054, 3.042830033700103, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.1600228944199626, 3.406632842056355, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.7994857445291583, 3.1554026701825055, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.7782374112729658, 2.889468834143719, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.6118011070510925, 3.0576353431248244, 0, 5800, 4, 6, 20, 0]
  - [59, 10, 2.3774144584213066, 3.5745935347469304, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.4872971746085588, 2.951932039682559, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 1.9854171100073363, 3.1086253699225503, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.5648316798014192, 2.773540788027165, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.1212943292315303, 2.431736356339423, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.5210807112174036, 2.734585132334217, 0, 6400, 10, 6, 20, 0]
  - [65, 10, 1.8297749194390465, 3.0636646596534103, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.8101634635007653, 2.853000690143009, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.068700287098867, 3.332333137900587, 0, 6700, 6, 6, 20, 0]
  - [68, 10, 1.5379977414972734, 3.0857477192541096, 0, 6800, 5, 6, 20, 0]
  - [69, 10, 1.906117454902841, 3.320954706399779, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.6992415670518444, 3.3060448439100574, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.6276162802350316, 2.994105443597625, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.7651969954307334, 2.9368716293543637, 0, 7200, 9, 6, 20.01, 0.01]
  - [73, 10, 1.8245894995310366, 3.2768857215948244, 0, 7300, 8, 6, 20, 0]
  - [74, 10, 1.2629298587676645, 2.6871947999104027, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.5763427513389667, 2.8679077571953773, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.8024542243150607, 2.743087647386897, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7093975255304639, 2.851154572950475, 0, 7700, 6, 6, 20.01, 0.01]
  - [78, 10, 1.4600099312998898, 2.791960900907367, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.6990200068749564, 3.0980206263214902, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 1.9143826565149182, 3.177861271762524, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.287493264560534, 2.7277441410167245, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.6626804342508954, 2.9611431235208787, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 1.5358054836290254, 2.962728731506539, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.1531102239133513, 3.0897547911159164, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.706252832974284, 3.212676855022346, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.155945262261567, 3.255913021811153, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 1.8113891055807825, 3.088886184444795, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 1.9831173530212742, 3.222611696718831, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 1.579833648327221, 2.9066720040864356, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 1.3482708525786173, 2.7470188277579863, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.2452166010595733, 3.3806450790594207, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.8630104062422603, 3.1234001303187644, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 1.7329074012549786, 2.728965752041952, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.5964980067496943, 2.7607930680607717, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.3169129523985275, 2.7968266488926776, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.800388490710737, 3.0847742655224195, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.3437247130400507, 2.816716037069828, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.0383971932279483, 2.46343303864638, 0, 9800, 7, 6, 20, 0]
# checksum fnv1a64 76535da972f421c8
