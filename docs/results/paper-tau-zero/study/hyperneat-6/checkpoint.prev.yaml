taugait_checkpoint: 1
generation: 99
inputs: 5
outputs: 2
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

rng: 14689916350138971788 17781185039210365535 15959074936198083134 250555797813703517 8843739554904040558 3753883121538235131 1718088556737313940 16591168689906983845 11276651010971604419 3622245072081359889 18144945940970136939 16334573328662005250 11613155482216602863 16170590471163009670 6795744095038687192 9456813692207804597 4392343362985756815 17419137506652389893 11041920307952877034 1563173128114312390 16736241748169268534 5641029360910943020 10270856148268309828 4052818403171006585 12179761848612163392 6038044859889696365 3566988683654088571 9324547493084364012 2964372978466062429 15711268740428322359 4813888386742524318 8938543281283237646 2985851315380898304 10371940259198279457 8075998716804236852 16159825249697042065 7596707960335219267 15942118407768250166 11857840976257123403 8697257471777770529 10127994892687995400 6503269963906866634 15026911533543679737 7331740082987092951 7629287497974028054 2678580369153384281 14428338858533167074 10626529562407325394 10640986980190132975 1277252104654636009 9138588691582486307 9852078764394352382 79069838316343912 15672627522461769973 9616004959561333353 9033075548058298869 14158107244192375091 10326918003842671209 8188541610731695042 6119132294500659119 14375575617094785073 4620565830493662621 6766223042833189905 1179622825965198910 12167853564302624018 14752543477004066250 6685246914203735668 5776091506690125284 8800609018430022839 14766811287087011870 9522116572407091356 13600850829757998621 13630126617524855909 4907014841923496633 1525678417136662679 7469776690542067229 11885619266185404923 2962017773168581643 9994277505159857958 7190883650112659576 14449426638970569313 16461273113233522447 6782051984340728884 9407785937524329897 6282540373436753142 4860833079613252412 8448460567811205784 9007604138951668307 8045680131069970241 14753202006506618716 5524737066748068599 14024046976487117116 12163220168815884507 10370622228307505538 2357939956144719746 18127660494001514831 9169506457345941633 4334583738226534527 2483962497735584719 708555429977197580 4687454859606802102 14188373946348398915 2664993904673789435 4566569271896475387 6919812438621736403 5633449403246636241 2912578680498335514 5317507019536946852 10660658062659736724 13750373716930789507 8013462805204537817 2685080068558135050 3467117636980890409 1924067826326514995 11232885985004828368 9864975812126474887 8024795222097295581 17743979233095915118 14835047592688675047 5505585112342312520 1314305125978013474 11631869999706203841 17168410212059176625 8224482684851786491 3440635931354002378 3491047712890397895 8318486271130622100 8536424442010145226 15852995104769999944 5557595662184618901 6826313179176825141 15277556485290224077 17656823564596550123 10994177256775424393 824171415520449333 8342863828625054156 13351722505193121405 10757676661999788655 8848244838759762192 9188320514112481785 317873534096701971 12881290998295912475 14290817806182858047 3994130170368819168 8316112714026411603 7116922936613176526 15973477626864186644 5445240875090880337 3260504774149016674 3070466801113275360 8782954327747450099 2245508479681129797 5225186899558859287 4087539043956296017 2321731486581291842 12987365927249307410 14000340213930345929 13486675232256168328 1191335481726573816 2112283218826151851 17544256689365947685 5613560388280179665 5543393633019940833 5210335359289405968 4782065676438988803 12712800564639808367 5068183259295371648 17813394536209351691 16110477571743849247 2424065448756995010 12142317840891583103 12622609792690635737 768798709063025892 6169731016200003195 8906155382038285022 3715812506292256341 10796369689857341449 9056764429444413303 14017552354680761277 15603158442666783560 4121323488174149709 2117751260560440474 12861992253583669302 5906326419084124975 17523152502289525821 7013345657304243651 13130040246151561402 4429202220836901514 12630204306770313096 15644672474784141369 11344660570317402271 6999465398001991685 10337614910540671549 406491946996407162 18242953778096418717 14182370775716218156 67137376715101461 9592012581106442536 13376542771915293987 6850113090863646960 6881285752094676815 14296541267001981079 17778157394536651348 9428686967204382207 10690718398208667916 6492208958419145644 11902410154099877343 2153503685720550605 12075699582147579663 18099287150606013897 16061119514624273063 12003392246545545292 14567500365162201333 10751517038515882732 605543330703256368 14333084853359331421 6137851182231240759 13230373337317850239 4377365635208812573 145554975575410470 5465448085154326355 9380676832603298257 15184017785762638848 14605602952664085254 2126189008147697423 10677326951119544071 7640584864908853793 8046515510807787729 10453124929311774597 771210771681757424 11484867612438057026 4951970528663393746 16630826315786246851 1100030051166890828 13881682791503345525 16492898760676739333 6686749985604458082 215828929415879800 10791311975773332789 3563319916265113730 11817956989181708549 14205129438898229961 16506209879905237588 15947243544450009520 1238530607258027016 2437823388601861723 14398095249005836337 5581080879069502231 3794903400135998955 7967792889344517642 8681661061921630545 1754531833934058630 5480876860067907445 12086643248202916345 1965309109749202038 8923544810522570019 9872885729970240462 1028600942648348829 10517580989736716975 16663093813434764165 8877441347643144059 11494514955304915093 32455135415893728 15658894809620444587 17295668044266327547 7353985136592289184 15302893843042509968 10042462848646919944 12324438326795878489 6349687652319886939 6035685385501571706 7184641105162608376 9060740051438205691 3977696116789907235 14626517079322778801 11347880620931677944 17591229641510844940 17280268807751179611 13772836313661824408 17578963832615189998 16883491215827995049 15106250051199762007 5930190405896843840 4529250833942434758 10695845366536769601 7215409984158516447 11199190022781179084 6928297162474121213 3291518915888201560 5416951073902557105 3609764868497209042 3643908222748509646 13572666645018991104 9708860704501176415 1475053166162827956 11712265577022332839 13829439082979331576 17084051710901546097 6669007740711223286 16502501216858891547 17234250213613610439 13239362954715292696 16943248739432486935 1051111844127662013 1875812157990280192 4385163991683116366 6203563107812514025 3668734184397377087 10420189830644091975 2825036311741923882 8907015890726032729 12853469010773859412 89
next_genome_id: 10000
next_species_id: 40
threshold: 6
innovations:
  next_node: 14
  next_innovation: 25
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 9, 14], [1, 11, 24], [1, 13, 22], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 10, 16], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 7, 10], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 5, 19], [11, 12, 20], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 5, 11], [1, 5, 13], [1, 6, 9], [2, 5, 8], [2, 6, 10], [4, 5, 7], [11, 5, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.0253024013988807, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.9335214468911661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8126911544577091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.319794030340076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45812995302894555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948024398109114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7570777575106542, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.1783350420727536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1099251680943816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3143877299511177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7982212454502857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4575064564384423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.9266381856950239, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3039394190362685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.705098928455582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4112013218797115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9791810813883006, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8978012932495241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1305841851493432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.294690237711711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 2.1289172778830348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7438696590581588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.601281553522629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20392698751180324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3863285433471821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.2093102382162275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3977709346798546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.6687865946683536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20950348493527682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7508703865246237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8920376421808918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15711574536835193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1981134290384343, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7832285021668033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9729854572248464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.018763558230373456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19751697787545375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7380996535784079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4959586692863733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3640679392585175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0492193182997203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18680985817647477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.009225638421133355, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.994010686608639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394376943421996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.851328011495296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2760472614004613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5164820814875017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3409036518692417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7575717177298676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7982212454502857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0932410959040104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4959586692863733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8220597040982764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.046609621519642, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4557765645909009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06188466511338275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.3697850059619325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5094370441339495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.757755817937772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0492193182997203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5643070370341652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.006950235427617, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1914468664581632, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4934547038653987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23004155566754603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0118261369980575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3642219696919802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13625711573082167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.269285488235092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.437006047580541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12388991833772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.713008365912951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4959586692863733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8152226317811742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408646423897468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.068926672018349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.070596200671046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1179578417246945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.9143598887416715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7165416883001214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.802754669950847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4697267673863112, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09563821814981432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8524689394601344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7078924273186311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22055508575711744, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6667473274997888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.294690237711711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5846375047799859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2597819007144853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5543491204483515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.319794030340076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6636279378815173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2391272819321204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.6309137875603497, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.7997970820184586, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0255866481653568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46658251245814125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.825628457706996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.7904830332980595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8582482189231272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2061294810828955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24764130619376826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4557765645909009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26986469941948044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8344025744323675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5786553506363323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08811955611003308, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0678261664424762, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7476624924335417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.017743764521366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.9617321090228257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806883668502969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2743272095907383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.761287291858713, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3642219696919802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18912098861338744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1663278000421924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3669424943164155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4959586692863733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4262769947834384, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.333416482093388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.909104559051217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.689706138580927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.3743208364288915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5185630942834654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2594242066855736, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7055391049788322, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46795678733106905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.822167405655195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12402019891599037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48602465870474154, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06416027164911142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.955902789400446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16578634138090942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.832608540487467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22590320457380222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6628580386779175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.593382812611478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026186782574088407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7369117058542776, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.090998336101119, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16775334587622204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26008578732055887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.746735043724709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2083120352663472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.536979632225887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10589746880077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7653706815769079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11436016719041353, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8947009807612156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8966395719644146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.141383959813817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5772471531083905, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.4032952867719342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43325001993589896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5535663392605206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.965661493717891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5846375047799859, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.4413216895547548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.319794030340076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0871049582761927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.807364909646145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.116839660066891, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13514616696049797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22869743584024066, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6524996093485789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8481800548276635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.82200786200435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.302774979375327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7430189473125928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.0536295511610732, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5846375047799859, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.699098006076875, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.205518984910993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12667254031344877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948024398109114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4285963371588244, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8524689394601344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.7233085507032415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2929253096791258, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45699173985069136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.689706138580927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.070596200671046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3545874458340907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5255583673936617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.858605972193878, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6597159963851675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4068689393600868, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.917571820654026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24132763313582006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -1.3343218824881744, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.939269153937769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5543621956247224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23004155566754603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.805634480566239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.3648314032304478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2923497029595512, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7486334621029975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.294690237711711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18498759102523987, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2137515380195183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6301165589406567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6709139006530258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.124511830607361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.119059988750978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.809945512015597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5160696651902297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6509892724383826, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2534045704234216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5516819170990789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0850345372064494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3479889902981137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8318093150780413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9262831844148381, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3143877299511177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7982212454502857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1554969174723007, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8987402308257745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11635881608719845, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09563821814981432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5450044711713902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4557765645909009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.907163482250725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.328775206657058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.849694521136856, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.7314210926877642, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: 0.4389355551348453, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.140117671766716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.738122980613108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.842910522867475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4514420405039687, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.38849960404926254, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.585207275533745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5296243917095058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.125628220267764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3701761186036113, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0894252602379062, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5466675021086753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.961332083857532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23004155566754603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2286894422143648, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3580479832597936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7612503828393338, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09563821814981432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.15850047795422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.577862382784693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1463827556517372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4557765645909009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8824073881158522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18977644620347933, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.3384595112845228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.345048532364036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8671605562579828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7982212454502857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5764382228306424, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.8796333913121239, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2001992670912784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.577862382784693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9264968934306306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.523787102047961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.6576548510079147, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.24350343734854066, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24764130619376826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.7904830332980595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5846375047799859, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5935140565535232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.319794030340076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.205518984910993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2814721310851043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8152226317811742, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5516819170990789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.518276161378526, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9800480546877623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3545874458340907, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8699262572125379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37465369765634227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8289648808382701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1888307487306793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.41519865118663873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01473769911838202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7353232778178986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.620548326290286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8405818765481049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.000100494333467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0492193182997203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35458980202101764, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.38849960404926254, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7454142840344079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1673593601212553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.7904830332980595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23192583732683236, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5846375047799859, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2995449130773399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.319794030340076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.205518984910993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4131125415836988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948024398109114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7979211537435176, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.367157458027308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.630510466658048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948024398109114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2534045704234216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.041996108099742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.028349260609135785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6118491142156253, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.38849960404926254, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0051968577343340094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44806307471840123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2852020476042346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8524689394601344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.823715077387623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4557765645909009, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28897845546595735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2278191498003758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9846552246338292, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02103262510642523, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3143877299511177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.205518984910993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0620474318586939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1209876317774747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6892984201563424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
      - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
      - {innovation: 19, source: 11, target: 5, weight: -0.38849960404926254, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5516819170990789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0850345372064494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22303995866541498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2534045704234216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.094740401361012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806883668502969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2985817305840639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6697199545338242, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7749673505172139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.9345708576619876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23004155566754603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.242583994627186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6353029594034302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04006537779104208, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24764130619376826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7532299666078592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3831338990848221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.7904830332980595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9296958581946688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9809515029776877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.337664441797366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.133181724753632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8524976867441938, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5516819170990789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0167479434243805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07970737318765059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9806883668502969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.9638361770563595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21231610678448504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33120615083171234, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0672594487662725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5936946246566426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3727071206878685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47113406283420783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9290675691123231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.1375443546818873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4161055090024898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1258753050682784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.275457025559252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.090357068049258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36948024398109114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7977239833255871, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8969616423467035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6561315526917121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.219961681944813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.205518984910993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5089994678013937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2136835219350285, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.8648101228200722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0078110968341893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.404333829686439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41766147271053133, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.058796996953476, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9390499964520856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8508729798742527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664114263748586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.006483152478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8524397808962632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05396160480022716, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43512356985919093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9002060223373931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.42816842794675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.222079745878192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4659011684701342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.703764811704594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8197627789365096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30178606759367965, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.432063912442393, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.7495005664530576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5516819170990789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0850345372064494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1909285633697375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.057772957598001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.662238285398534, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6387681920781791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8501237882922923, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8842624974020541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06463436529823152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.860695156804083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15479579223857254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.228343806197761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26902539354913624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2257411587877804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8816392007878817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6998187181164737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7995939573699182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6608616567742898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.07679892660865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33296777525782634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4464917399091811, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1571168529640499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6274557979345919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8852465458557432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2915892126777728, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2234497614038985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2669423053018163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20699857738130184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1855107771202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5358700131886599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08175905487978719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8382661034870331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271596873920856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8960263138673831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6010737883065282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -8, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0842761215525106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40237418628124866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7055830790672581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4293586915830565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7574046737828151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.723815986296662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9791801054623763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28563248677985176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5202395203957942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 2
    created: 0
    members: [9902, 9903, 9904, 9905, 9908, 9909, 9910, 9911, 9913, 9914, 9916, 9917, 9918, 9919, 9920, 9922, 9923, 9927, 9928, 9929, 9931, 9932, 9936, 9940, 9941, 9942, 9943, 9944, 9946, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9956, 9957, 9959, 9960, 9961, 9962, 9963, 9968, 9972, 9973, 9975, 9977, 9980, 9986, 9987, 9988]
    representative:
      id: 9852
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.43096983098747343, enabled: false}
        - {innovation: 1, source: 1, target: 5, weight: 0.5427805683441674, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8464744426194082, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.659698445260532, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.9221662596531015, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.631208886727517, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5804522664316503, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.0492193182997203, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8597859347646308, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
        - {innovation: 18, source: 0, target: 11, weight: -0.4849991608766778, enabled: true}
        - {innovation: 19, source: 11, target: 5, weight: -0.38849960404926254, enabled: true}
  - id: 28
    best_fitness: 10
    last_improved: 83
    created: 83
    members: [9966, 9974, 9976, 9981, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9862
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.36831218832928814, enabled: false}
        - {innovation: 1, source: 1, target: 5, weight: -0.8578583705675207, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.18921747078705692, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.041047143844212, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3143877299511177, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8773421953444857, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.386793856614801, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.475746950695889, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6928293876140317, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5577598748583645, enabled: true}
        - {innovation: 18, source: 0, target: 11, weight: -0.2374903465349352, enabled: true}
        - {innovation: 19, source: 11, target: 5, weight: -0.9527078222910805, enabled: true}
  - id: 36
    best_fitness: 0.6576408848026918
    last_improved: 98
    created: 98
    members: [9900, 9901, 9906, 9915, 9925, 9934, 9935, 9945, 9958, 9964, 9965, 9967, 9969, 9970, 9971, 9979, 9982, 9983, 9984, 9985]
    representative:
      id: 9814
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7503812395782297, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9359009086336737, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.29042866116661403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.023114670472052457, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3684105480569979, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0617470596842171, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -7.316964863201559, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.27006156994789543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16159224350987503, enabled: true}
  - id: 37
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9933]
    representative:
      id: 9833
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3945504083502012, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5314796497940006, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0798891934965134, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16503997391423875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 6.092627307606491, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.107905928204623, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2077367003444952, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.22053132457838964, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5777212933666467, enabled: true}
  - id: 38
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9907, 9912, 9921, 9926, 9930, 9937, 9938, 9939, 9947, 9955, 9978]
    representative:
      id: 9907
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8127746518116457, enabled: false}
        - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.30599425000076685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.20950348493527682, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.9666411720364065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7530608144724584, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3805636513013577, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -7.775265537516493, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7508703865246237, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3465825618697398, enabled: true}
  - id: 39
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9924]
    representative:
      id: 9924
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 11, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.451072711619207, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.38432443802301, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8736272604447389, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.13206221796708928, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.8858727469841425, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9703943092146389, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3133200623962569, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6735539967461983, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8417995314725648, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5621112295529397, enabled: true}
        - {innovation: 18, source: 0, target: 11, weight: -0.13457335296292444, enabled: true}
        - {innovation: 19, source: 11, target: 5, weight: -0.788598721294741, enabled: true}
champion:
  fitness: 10
  generation: 2
  genome:
    id: 252
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9947168156894277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0075856664444292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04490378963169239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5208462282604218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0665934125135734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45789457124705757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0027720879469397275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5111021445096802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41795237733059293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8700899332144405, enabled: true}
history:
  - [0, 2.633801538360789, 0.06898632439783378, 0.36452674348898756, 0, 41, 1, 6, 10, 0]
  - [1, 6.900099903755903, 0.24976891927229466, 1.0133487033263269, 0, 156, 1, 6, 10, 0]
  - [2, 10, 0.4056335791076993, 1.3252863755169129, 0, 252, 1, 6, 10, 0]
  - [3, 10, 0.8417525854868709, 1.6967216176250324, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.4385150573250984, 2.1392443041023643, 0, 400, 1, 6, 10, 0]
  - [5, 10, 2.058438077704728, 2.841065053955103, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.1396879105730533, 2.7743504515525212, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.018103819213813, 3.0566842738288935, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.305465148068609, 2.9725051883335487, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.5980778569812792, 3.050406707352848, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.3052890456654773, 3.2852570334821376, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.779937203585984, 3.3390177586089953, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 10, 2.0130313634085493, 2.869729960998531, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 10, 2.553332115237888, 3.3716973053195844, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.7824566201969243, 3.4693637382171745, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 3.03515833144623, 3.5119129337751698, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 2.555510158021744, 3.087240565583592, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 10, 2.8713306854381218, 3.3861238951727364, 0, 1700, 1, 6, 10.09, 0.09]
  - [18, 10, 2.383306131094171, 2.9186170006486005, 0, 1800, 1, 6, 9.96, 0.01]
  - [19, 10, 2.506787811347543, 3.219464153685675, 0, 1900, 1, 6, 9.91, 0]
  - [20, 10, 2.3735470099467393, 3.2497650024842226, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 2.3749175349974805, 3.122451329686916, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.3739088532003256, 2.8059525666335694, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.350418736836183, 3.0056204149342274, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.8767414038423906, 3.49401341724258, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 3.51066650587651, 3.742500216835873, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.8688722421638095, 3.2031327093986794, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.6551058602514552, 3.35049575518544, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 3.3298300676390284, 3.75467454647098, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 3.4162545347193105, 3.7046265685884885, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 3.0485194486424416, 3.586925237676002, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 3.604505358374116, 4.021854090459104, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 3.5664505641102524, 3.643512216153454, 0, 3200, 1, 6, 10.02, 0.02]
  - [33, 10, 3.604879218682508, 3.8734303007199378, 0, 3300, 2, 6, 10.07, 0.06]
  - [34, 10, 4.1244322009155745, 3.8700223763350037, 0, 3400, 1, 6, 10.09, 0.11]
  - [35, 10, 3.883774082148224, 3.8098361258326086, 0, 3500, 1, 6, 10.09, 0.17]
  - [36, 10, 4.387559069710782, 4.210030536323767, 0, 3600, 2, 6, 10.22, 0.29]
  - [37, 10, 3.9792646988731057, 4.220672779276645, 0, 3700, 3, 6, 10.25, 0.26]
  - [38, 10, 3.3160836352054512, 3.8116728174544803, 0, 3800, 3, 6, 10.37, 0.31]
  - [39, 10, 3.825976456888638, 3.995288453591522, 0, 3900, 4, 6, 10.65, 0.49]
  - [40, 10, 3.732311822943929, 3.7572476820877716, 0, 4000, 4, 6, 11.45, 0.89]
  - [41, 10, 2.71025410986159, 2.9445532346459515, 0, 4100, 3, 6, 11.68, 0.94]
  - [42, 10, 3.268397841846465, 3.537609730585068, 0, 4200, 1, 6, 11.19, 0.91]
  - [43, 10, 3.913208159329437, 4.039686936402696, 0, 4300, 5, 6, 10.92, 0.8]
  - [44, 10, 3.802864528339521, 4.105518014881938, 0, 4400, 2, 6, 10.75, 0.66]
  - [45, 10, 4.292131566041531, 4.198948876879859, 0, 4500, 2, 6, 10.93, 0.74]
  - [46, 10, 4.160131709739562, 4.340935442846134, 0, 4600, 3, 6, 10.82, 0.72]
  - [47, 10, 3.57225895318139, 4.052854196282891, 0, 4700, 2, 6, 10.65, 0.65]
  - [48, 10, 4.016822392047455, 4.324579715669212, 0, 4800, 3, 6, 10.73, 0.69]
  - [49, 10, 3.5058478939622897, 4.233066327044651, 0, 4900, 3, 6, 10.92, 0.74]
  - [50, 10, 4.239914869050527, 4.212555056101552, 0, 5000, 2, 6, 10.84, 0.73]
  - [51, 10, 3.789904350806867, 4.278264170371806, 0, 5100, 3, 6, 10.48, 0.59]
  - [52, 10, 3.6504862595708905, 4.022271210291105, 0, 5200, 3, 6, 10.4, 0.53]
  - [53, 10, 3.998632740866549, 4.073333794800856, 0, 5300, 4, 6, 10.81, 0.78]
  - [54, 10, 3.844967606791461, 4.046242296708829, 0, 5400, 2, 6, 10.6, 0.63]
  - [55, 10, 4.107746225640699, 4.353446080602398, 0, 5500, 2, 6, 10.38, 0.55]
  - [56, 10, 5.392292384801865, 4.379682150112442, 0, 5600, 3, 6, 9.49, 0.11]
  - [57, 10, 4.64294456749488, 4.479943015560193, 0, 5700, 1, 6, 10.1, 0.37]
  - [58, 10, 4.79593747772248, 4.59034390057008, 0, 5800, 2, 6, 9.62, 0.14]
  - [59, 10, 4.856079357354562, 4.546672568862272, 0, 5900, 3, 6, 9.5, 0.1]
  - [60, 10, 4.272543179841382, 4.366285884598508, 0, 6000, 2, 6, 9.29, 0.07]
  - [61, 10, 5.821456540541112, 4.362645762625808, 0, 6100, 1, 6, 9.36, 0.06]
  - [62, 10, 4.682069651785067, 4.741675640486655, 0, 6200, 2, 6, 9.58, 0.15]
  - [63, 10, 5.173155573305547, 4.600574180258495, 0, 6300, 1, 6, 10.27, 0.49]
  - [64, 10, 4.5006107765832075, 4.5509478163839585, 0, 6400, 2, 6, 10.19, 0.48]
  - [65, 10, 5.824889012502399, 4.563345638756603, 0, 6500, 2, 6, 9.45, 0.17]
  - [66, 10, 4.565259671891849, 4.289826044981292, 0, 6600, 1, 6, 9.59, 0.19]
  - [67, 10, 5.824046164209135, 4.329534633911091, 0, 6700, 2, 6, 9.35, 0.08]
  - [68, 10, 4.964101162915287, 4.435971211699227, 0, 6800, 2, 6, 9.44, 0.12]
  - [69, 10, 5.7182872764579304, 4.518958564532025, 0, 6900, 3, 6, 9.63, 0.22]
  - [70, 10, 5.38224633243999, 4.689159252552958, 0, 7000, 1, 6, 9.44, 0.14]
  - [71, 10, 5.3454532852231775, 4.454227316436171, 0, 7100, 1, 6, 9.72, 0.23]
  - [72, 10, 5.208060520910683, 4.654177464276925, 0, 7200, 1, 6, 9.9, 0.29]
  - [73, 10, 4.657203525211392, 4.565037895187549, 0, 7300, 2, 6, 9.91, 0.23]
  - [74, 10, 4.6318718425986996, 4.637009669855192, 0, 7400, 2, 6, 10.89, 0.55]
  - [75, 10, 4.826165054077406, 4.544303789502238, 0, 7500, 4, 6, 10.11, 0.2]
  - [76, 10, 4.460927622726112, 4.467358940271564, 0, 7600, 3, 6, 9.59, 0.07]
  - [77, 10, 5.030050508867237, 4.3536256800345905, 0, 7700, 3, 6, 9.82, 0.22]
  - [78, 10, 5.488881797161849, 4.343706350780263, 0, 7800, 3, 6, 9.92, 0.28]
  - [79, 10, 4.250853805200447, 4.3277130171999065, 0, 7900, 3, 6, 9.79, 0.24]
  - [80, 10, 4.823288890302588, 4.303138155250587, 0, 8000, 2, 6, 9.57, 0.13]
  - [81, 10, 4.400264609851605, 4.442165348785611, 0, 8100, 2, 6, 9.82, 0.07]
  - [82, 10, 5.394299812380133, 4.632357790379945, 0, 8200, 2, 6, 9.86, 0.1]
  - [83, 10, 4.929775705063326, 4.460355337537498, 0, 8300, 2, 6, 10.02, 0.29]
  - [84, 10, 4.95209046139653, 4.627752636703596, 0, 8400, 3, 6, 10.34, 0.57]
  - [85, 10, 4.602925670232295, 4.089979372840256, 0, 8500, 2, 6, 9.79, 0.35]
  - [86, 10, 4.142601597533128, 4.42356779337535, 0, 8600, 3, 6, 9.93, 0.37]
  - [87, 10, 4.403266594565858, 4.546295958153715, 0, 8700, 3, 6, 9.97, 0.36]
  - [88, 10, 4.169347291302669, 4.612731792720681, 0, 8800, 4, 6, 9.89, 0.36]
  - [89, 10, 4.397814114848434, 4.533583785188745, 0, 8900, 3, 6, 9.53, 0.17]
  - [90, 10, 6.010797663785889, 4.6202945622616935, 0, 9000, 4, 6, 9.21, 0.07]
  - [91, 10, 4.380701312798814, 4.434329935581196, 0, 9100, 2, 6, 10.35, 0.64]
  - [92, 10, 4.292332297644902, 4.385504453748013, 0, 9200, 3, 6, 10.17, 0.47]
  - [93, 10, 4.852707758822915, 4.701269889037799, 0, 9300, 3, 6, 9.84, 0.38]
  - [94, 10, 5.614413802198842, 4.683840865758616, 0, 9400, 3, 6, 9.65, 0.29]
  - [95, 10, 5.19300171609489, 4.67357665926387, 0, 9500, 2, 6, 9.6, 0.23]
  - [96, 10, 4.930912751273339, 4.5119472970985415, 0, 9600, 3, 6, 10.21, 0.46]
  - [97, 10, 6.15327395708098, 4.523485184410884, 0, 9700, 3, 6, 10, 0.17]
  - [98, 10, 4.5685014211935275, 4.545684686705212, 0, 9800, 4, 6, 10.09, 0.31]
# checksum fnv1a64 7d524815b1663efa
