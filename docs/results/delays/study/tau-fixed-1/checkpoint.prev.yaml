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

rng: 7072956746532341005 14156512977594759860 11689293040101912294 2647515159815530912 1124509683961313595 10549514224050688360 15370083143253669781 4154125351025984163 15291530138662467214 15813841917946055494 12435437066238457667 832851936175886373 732518030712472101 15815085060351662345 4708963497520498352 4578289791789312611 8857281346036109830 8364222477945389681 13673458473018132297 13803944322395749373 10496958077854538543 4188409276519762887 15379949066742086252 17295506895712580409 7182652142045976090 10738556415718361109 17828090759503285225 3446566322202351248 9175917197543081044 11725545936171339684 10237069789667718620 15574715584204006785 4412396628074031287 1429915182185153361 3012334933882945560 10379389282710535212 15578679443540926004 3382303514892824639 2919748288228553714 10825087742034981682 15938614953482163407 13187477379744420348 15984793337289551152 7987310691384575595 16029556995660602526 2950700305220474561 12152809351836743653 12576143367376000063 7257780924084337640 7937053803339812702 5871917551729235007 11951801833031735451 16209856259434466369 3203020991251157283 8820286005202902259 14748723743088361940 5105260322560553381 5701904853539605416 14920873866051758012 2718514211222164844 7549866519292225159 831033459465322142 8415748138546289746 15241136932021993595 8657271229527294591 8388248312804816697 10853797762917267270 1817267805886700415 15441016510407780632 2339317066990974390 1085355502651827449 3401806552758686549 5124167838430450427 2081130990568778954 680496570085571205 11482543913823202279 1275024258847248750 4199432978676762229 17898981577218128084 14342256433814848139 18214241034783375378 13417723381086065987 12635899610518491089 12375440382770452396 10856166793644026725 8480630912450754444 3440496590494045426 3299876962520055765 12347932092940345077 10424956649298531616 1975270014618125065 14191344206088819357 2841786968548404705 555455227554989700 8508691960319014729 13058348861702017443 14827337552748334602 11419021031327878530 6882635829282395740 13209136068711787090 16537734861585500973 906225990004348193 11454349793697829803 10538018751101911084 5728587106794330802 15490644750813372689 6852123822823998963 13495144474592067881 2073986385600779934 6693878438674797524 10073910029144419164 4769483802557698241 5537154057871197492 17831453442104962848 3715612842099157502 1114428385022017809 4397509984590899748 18103258803336564624 16124063628213176696 14585900287952553407 10051051579212398852 1087037285724489927 172685568201670546 16467069331873326522 17967384328507663690 12047661738691927525 8153030857614793994 7841532843463537396 9400038904380220691 17980502454499920186 9036196422883346435 15049119562338484628 3389170671474728648 5870408469224590718 16510798911569942097 13203981958979822883 5496342884508393261 10574279605274958471 10543282016064365448 14076346950221655925 13676131197075948900 13948316760342819663 11635596747805551101 16454096521947872591 10216368711197574200 6532710008158465724 7493084791974573340 18118029964768420906 11718129603559491994 3494196276071737846 17970929525312411004 9876384208824011012 10006518066316852872 14564248021600010335 3485881861732192302 10342299096928038551 4386378575567041961 1004145648078198000 2991900365478292222 17564557169213348313 2761268772139824464 15207893137528295670 12523719486244357577 10420530349556187463 15138432193779296387 6742683118216777373 2570810711660022181 12680995088666429232 8354575644490176840 17304128473823063443 10082505514569917221 5607156007654474031 1763110299279946879 925312087055130068 1517830734004500468 17522744538737831596 10349557636088333624 17165228223403847554 106846494944693055 8018962013222330089 6947199830402394969 1485584500921639421 12117287939095594795 16203569126152865680 8514609582501082304 3430259797292387685 16181404039567277465 3812077077099871744 10974844611520575698 1269054544270810700 10741108857696922532 15965545261727309287 327639221169761675 7087005957872875955 5126151990418701044 16548275656148727685 14197564530781895847 6343504683112620978 5069071349578121240 3673378897057465585 5959779863948476468 12910133832321147028 4072103571385130448 9394538753625655492 5285901056645320983 12505965810265016068 7329594965594132599 15523027517388121486 1055160129921409971 9005369856617342527 12317955800651342971 9381684851688578034 8082368010946298821 9950013772197658573 11385083464764820161 10303954188521955667 5538725178312030829 15141997935305049157 10446102272445703916 13346562810308600838 18080467737820532016 4467576787544754915 1308514035339457320 13390255311858122812 16975572294491104820 8581300831817928868 10012882085998147481 948188884302089378 5528047391046998652 2007972239530119494 17993619792678985426 1719063541326140458 6594846103751951437 4105065280212204343 15378760604574622313 1260066468960093180 9243130262296338289 5723008848994395154 7971820763733968207 1036019445240765638 16167363186054710803 7159421867295998123 1564737315351812127 6095791524185815247 8472624414212821667 14340226000554475432 11094826352956700097 16861746214755167019 9293637727111056097 13646741250259603603 2441672955793763435 4315091282142496869 7374721691413890649 14282654043753872378 9055063077529229595 10010641170735751084 7327411081708422035 14390459880155210221 16556361462679193419 12612746901549994135 15746868302341481774 8500195190976755459 16600674761747156312 7258882923420647175 2521907791539729550 2883693005308048511 4403295534693733389 13983421058445979190 5241896458293868 12274273050520951783 6838160872840456432 10992450822663372267 6350596157787860757 15265007363193314372 5581969801788315744 18230134035622989652 11082254836618353170 8008719321257223685 5062649320538124720 15755255034696440904 14183619635776589008 7247512254145931931 12453947055935598195 741288484499190223 1178721953972486258 2979368567328042947 12973378904400106725 13443331692337913118 9618055739404640180 12786238890505702271 1697263646495379664 15965820820320999792 8264712233279146443 7128444712420695201 10130282959907509447 9355648142381208080 5492179576990748268 319519909084551983 15528093963256476170 14531662337050629421 14180118767765095767 16994045494538264031 15192824379993640609 3036397860759745827 14080428189586980343 13053492773790159092 6519223601542991846 3161234224748726868 4578893236440643877 890048936097695328 5146677348365267720 1537437845314770424 279
next_genome_id: 10000
next_species_id: 201
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [3, 16, 34], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [4, 13, 28], [4, 15, 32], [9, 7, 21], [10, 5, 23], [11, 7, 25], [12, 6, 27], [13, 5, 29], [14, 5, 31], [15, 8, 33], [16, 8, 35]]
  splits: [[1, 5, 10], [1, 7, 9], [2, 5, 14], [3, 7, 11], [3, 8, 16], [4, 5, 13], [4, 6, 12], [4, 8, 15]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3512917877029689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.954133355539659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0961474695498163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0870248557182379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0586316653015793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08393445568638047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0200167334869472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02139464641172306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3897083556100402, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2859600342413389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41604093019296956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10619984436071767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06527051260735717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7927557348573684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06050949940533634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1699947860567472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7614196998116136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9653256492319358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.283703669777611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6706443529079738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7013081286251732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.822156572060809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13006557389776008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1931112419318952, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3512917877029689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0447962077428323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7749958971476226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.351404478022714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.954133355539659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0488929957772088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0961474695498163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4366856596154527, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4064327260103449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42746689759919176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.851372495858994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5092566256854963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29699789563249346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4733862476761406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.587555772082763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2785231241151012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2901358676238486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6641237594016818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8347460495627999, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.899271195040269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.16669731755901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3565486796662839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524051487528622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4083639726032381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5650056363252361, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.956509227841984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.271660041379218, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.648833647274798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9820519679208739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43636334313304004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23544208341094475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0674018147421467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6523809542408885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48270579429180893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.344786787716896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6396803145157879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.201272580352075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17760729919430734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21980897467733151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19640156607701642, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.258804862669776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1720925045187476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09381978342508845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2990560256963395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7463094917542671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9867614416012709, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3936227489246795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23850829608857982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5342816984822223, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599470472298052, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6219970925756811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18479707881880036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1530156421416806, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.954133355539659, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0784525653578956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0961474695498163, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5487870853049337, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3294730684260307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.767385536275521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8192156666666075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7628792463907447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1370218660073579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5997269127786952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7416974948485981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.379452416502409, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2955140227591515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.498338435305061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3378707782256971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5266751745125073, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.617594549194349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1440096229273995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6092673895386327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.274749865459664, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1281386057572322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7744859676631397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3572422269757163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6648921908212886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04593614666851087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7033738472101225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 7.344920500269795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9399954901886465, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7722393716199787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6242637922686076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42320655277173813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1659459078501229, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16975860339263937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7564012671784652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7792888187923297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.496001779818288, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2130121339208637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4693260966752593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37934488391503596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796330606518779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1474651121162838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7557338009094219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4305222873683228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.557457592925323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3409095334605774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0395766317739588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36867261314388267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2204861707762555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0757190805433354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3751230431293962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.037159885815383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367033404825284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.270021264718468, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6120755863051438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.967940330996528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6456446971896603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.947683334690657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24581055728024426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8711221603879895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8943683631274695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23712680667688057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05564973028954956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2226049125732126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2696245261562463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3405391400054247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4552522550069864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.596308381553129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7381879926719324, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9851603814403469, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.048827485127957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100975942567046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.013603016377149, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7892885799459123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2802221204841382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7380365095701351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5109098957092555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4827129125794425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3239081371860335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1731923695750486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8145998226247549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.47112491542892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2746518105441181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9229728933762217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8864505514138634, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.96750482629106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.528836071317754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2802221204841382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7380365095701351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7022038440735086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.620710830550872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40420058124765035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5028054355894112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.939157134010371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.833438376952529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.130102149589394, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3405047853761727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7627233374351824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20892944593196872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15566334502593535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6006031438654582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8145998226247549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.018373717136125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44083884573332455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.872222276103603, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.697398945205886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4693260966752593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37934488391503596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8332953417029354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796330606518779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.486492401077898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.018373717136125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9189072099880711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4613083720531859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7569243464703698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05055462122043102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23291799774590033, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5098424124889542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8145998226247549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.0194813606957505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5721346267206268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9651870406295027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7822238315285155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0406284968111557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7245890218318748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.415608125397289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4442940044964433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2832001164169244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.419085225672799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.481123665250909, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8711221603879895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.557457592925323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.355499298955628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3452734300921777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7950070056515437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5571859539116739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.43029457659834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.630970328364843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09197028142148356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5165918175438406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.367950072848361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.322194188821536, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5202783463346781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8196921820761418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5765867386900072, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.132919937207529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5714143972993678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.3455162996255945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43657872417281185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3751230431293962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42807619730374524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.367950072848361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6120755863051438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.894134206577795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009960438296550952, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3345004271720298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5502754960750703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3209162120416056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2278504477237538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4693260966752593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37934488391503596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7122826224113369, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1449132998526292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.009791724327875784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.62884793744609, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.015350687987881861, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5870742670586597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6119065274615956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4561871572639153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0754180073693291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4319837783461784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6464174809428849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.965712423529494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1474651121162838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3817249338598889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268752890717924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.557457592925323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0974091594664226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0395766317739588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23210935376248282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.35557523356664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3751230431293962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.620710830550872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.367950072848361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9653875706967465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5345547621899173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.947683334690657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0483474737174694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3345004271720298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5765867386900072, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7623458447783724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.0424927898398275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1862492784723961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05738944429257867, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1034438157964743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.596308381553129, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5599788397095856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.084025571121275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3541634995397622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.083442888139557, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7380365095701351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06961075652985077, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6006031438654582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9828388322230631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.018373717136125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.109795264697525, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2130121339208637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.849100349115086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05733770800229757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15949370731717671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1862492784723961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2334767348134994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08197165556098002, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8998290214628684, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6153688515960088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9006061746073094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0395766317739588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8176763454638707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06781718317921429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6796330606518779, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.037159885815383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6687698816023939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.124261441450291, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.018373717136125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5380326308419524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.003004029791855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6584754697740229, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.407023802269049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.276303540583237, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.2246981643175525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0395766317739588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7380365095701351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20060381445007275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.620710830550872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8310309661174452, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.9419024329562795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5746290883811263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7518107520483589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.34525556811080826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6119065274615956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.3455162996255945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.727698583579176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0798566902714826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7593739254385556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22744631597882103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7943571175948551, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7217531180192387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8788848543129517, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8711221603879895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7018643845116264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.557457592925323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2981041648623683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10561698024514121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.789128089978849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09988040614233915, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2334767348134994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6120755863051438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1863823100061013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16700871440621895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24581055728024426, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8788848543129517, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5234784479682255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.560381376634064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.062045195258494584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6142099742599054, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3706689432588176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38716454896358843, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.620710830550872, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.186703065523758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4423258980126454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8145998226247549, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.259330398411148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41031164910453893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.833438376952529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6398970588883675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9408464771165288, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.552602896614333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2824601954559465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.861395927882601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2866633772103633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1654216682356495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1223518278604003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06781718317921429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25956650783856416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.9057926816876307, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2178068768645889, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4162087114221982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8916641034501627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.189177120517225, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09434203581058243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.833438376952529, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8100685149612281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18825771339736286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.186431878890156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0017737400919813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2359754915072383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1351992319190742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8417111114940197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6683123954488541, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9722853558029783, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.842763393813613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1944656595552156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.896813469453201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4597412090509474, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05086636326817573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.982640336772246, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5123136957357568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20493302221529786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.618203835725446, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.287996228946575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7933220315353278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981243933265856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4355844702945971, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12833252158580058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.91531492609715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4753111241789725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2617702220659495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12110147774660651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.019482209519037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165931118172812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7544692082593558, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.991784444053865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0993811164554703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.975338921117366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4232521549375274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.208873332331253, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4321587149949502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.146215794514755, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5232385027440516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.913037192537115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.149653294982901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15735350727835812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11512963196008591, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9578253328750359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8443946720105397, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.4601059443682396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0017737400919813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.910504606465777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527631607238579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.819522089845738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6073793413945698, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7761209096369056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.925228059164519, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.815396008018976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.366471566142953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9481294420363975, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1541662456027693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.555101397938331, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3794951072723063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.462010897976287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4567104965456098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8576114099462914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6546960805588131, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4595281995252, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.133146108624463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16571842178893845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0045212207224866185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1632677769581385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9239889628338576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4906856947295754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8536971523258661, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21156131957820135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3377648832650537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3455744291542311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2703596195390678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.000621568098324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9417015170852716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1353529077499454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06101870199380188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.657791594267919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20718481430441987, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.215706036718884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.5372767239353524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1026614131297197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08764871906365679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3455744291542311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016356068864949697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.000621568098324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.618203835725446, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5486380511530413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527631607238579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15151888448771222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1632677769581385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7769395411265124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3427868718809854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.000621568098324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6729345400726319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.79502088144342, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8527631607238579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6956309363541594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1632677769581385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9239889628338576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7508305544922496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6851391315965913, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.520985445773005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3455744291542311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1565234588027915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.549419514974999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.618203835725446, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18239916825669122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49976365486514274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4602257273933529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3029786374653568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.286221700144213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.921023659258117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7385267045975717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4649421174595596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6629882649345953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7555174158211826, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.508395199430093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6745156754933919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3448977919183421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9319676899710164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7519331195962906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6022785984134573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5599192656826855, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5294926196349046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.3534959637885193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6261844270171562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6621628304518874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.524007832776696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1389815931940621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9402318517798505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6987314346617702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2355489695127757, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0576007187139767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.575617224222837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9597973021051208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5481860863312102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.27931885660584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7361508796693474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.039237396626692456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1370376947919603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10695378482627937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3749181500087838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2916908933361033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.7069038707479205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5427058794319068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.748211133057721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4035788372531397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.723466323273783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5295895656804819, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0329695431219474, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03441317863255983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9778140626284882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.682323164193717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33561117372678073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2403246439901648, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.387544239995809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.369706972967277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5547523973332464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5158371029505882, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.606856526105159, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5540025824004489, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8442693810205494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.948487411576293, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1801359569233023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7860603019897836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709528036951121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7757632213116252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6728533350194568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09172421215201798, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1941037303344495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.33906398141029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6048176478054578, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2089695386406213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9780240000701075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5094724886546353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1725294439308716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9780736300663093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.848928350318674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2265890302475577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4188742122319997, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.187951650307166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7768201428786825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3026592618085386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5240150999049258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8889373211409226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1348412534935823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37725285340146153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8079194521129809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09979990166188499, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0017737400919813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9474287223297413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2535414361062986, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2526098510145287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.141416553096549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9062011931020251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9807996017378877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.779745530759784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5607793385259069, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02955295042572989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.864862707942998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.30577751290780353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.4923773279164654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4115701653608148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1802331820671093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.84449212940454, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0017737400919813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3184002162803992, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4039583095748025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32509322795150375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.293389494369241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05431069000454636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.023502680345913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2621835592132231, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.000621568098324, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.618203835725446, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32582817497317407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6105455615518623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5180406742698352, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.882593600031579, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0621532593350036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7528877795592699, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.773564743930814, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.819933657083889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35085818843982475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1224785027660076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9672394299704783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7742571584319217, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0398083589819107, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.318731507512416, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.460982435106571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.166735011741256, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010921844025905403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1632677769581385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7250793252523449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.969944725905509, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2920678126042606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3408412460518113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.603639118995364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13115124822257873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3411811560750113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6138340944600682, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7483191429165508, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8047048502696963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.447316773154955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3088069618102091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215869397574155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5294926196349046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6734675966919169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29953191020322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9640061089909765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7810238011182273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2295552056164425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4999978445663479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9637696601391208, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4389687948750365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7332463636733353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1570239862080856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7811792399035913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8440278144969002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5506798539721338, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9451170423064922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7097562522987196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.76794595556401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40416933213605083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7708645597880011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.925443735977902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.089496726971535, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3998233493266046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.194873454951321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6672013333570467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.485213404777795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5294926196349046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.90974474405298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7277445618899288, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9789944126939236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.135763883450882, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0453012784335094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.5202288596803974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5208922225848649, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08570936463918, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2488885209547647, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27824337303524294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.618203835725446, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.940100255596551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14737971392471194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5221181732466524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.751012304020745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.688651953210497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4128774100410112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7337580218745026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6576380880500627, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9526409413105281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7482793562919187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47277699745641555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.01706315023792404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.47537552000891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1217881145837747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6291566588969073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05639596625776666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.012061508490795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5521162956349421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.47692142761730394, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4932285754056271, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2012728496963598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.594230519205321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37065351720452455, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3236681076566177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.129042733836971, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0610331900971106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21867855000219472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.294013238328467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2291652129506618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4654815625803879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48814481459572145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30825892466352856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8304119063256437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46328846013526276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2458110570855918, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6595594921271488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7431570286261914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.3987435756419515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.488263899811964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9224845235289296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.076930243437862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.928402344890459, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.361555135938612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6550860206414284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3170957994728125, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6073125414370129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20860387451792556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7178797461831468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4570785862232287, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.547365583973741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2309599207423085, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.921901950486586, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5284231668000616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.625095007190676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2968749269229155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.021937202010002932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3109754393093966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1490023276831024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5355881495993955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.453861271116814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.573725895257245, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357919293554216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 5.113130812725255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2141908416945193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0734742900433571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.598016590248923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1125740801301944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5923096736851596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8988014441861696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7460453868162438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.247487415621175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7557436627186315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.554106509482359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7538814780405836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.086945624905374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.399574889219853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.352148767168177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5025193460751819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6166944435703441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9972094549108537, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0026743054839762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46347647381721024, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8091148924499326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2471789265930777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0986278734769994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6515212041866211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.00430867380595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.717866036046705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1168794670601994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8880907583112603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.843834084394448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5449328947995828, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7086941095561347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.6997467994953706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5640952036992793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.435118688737806, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6502732056110332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.494436327143098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.997196533710002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.847303104586699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8806270924919507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0775611900843565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3096482835337538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.006229368883242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1900529461940663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4302837615191377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7469218991822711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3069717234721145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.393443159323555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5497580663056394, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07926052527755023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3096452119228351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5136676457554178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7399228812888652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.533047664473972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5283007696318451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.01023238101038, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9881381318863829, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6159634960666374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.017171390181506485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7447023213113515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5937093102825444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9832913574651897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8244483562149811, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4655817342195934, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.240398855209123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7951091456301094, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3724586133895986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.177946043473683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2799988934222408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.444867179770732, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45345772174101684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.216361947900664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8425973184125544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2120340205846296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8318432432604395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03164904303598054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8427621902425042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17947589379607787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2390085679774065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9470952654056638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8820963853283812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.020371345182582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2951673230629559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.692675146674785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0239746178950866, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5234568716683299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3597957248425263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48392032200246815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692763603457065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5235107970963032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19874811612418558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.892608130842293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3583542343029298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8165931671848518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8940286724495706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35365551631441494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.027809995041413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.065032765549099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8912465114051884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7459106877360714, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19270249868365452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6086455853704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.413057544967421, enabled: true}
species:
  - id: 158
    best_fitness: 3.7531109885136473
    last_improved: 84
    created: 80
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915]
    representative:
      id: 9802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.423602033065293, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.7604469645829224, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8659688260573124, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.47473601978201074, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.18268769549718814, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.605730970477884, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4065850019907612, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0876163105141978, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7027906991482302, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1314284537303236, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8700897119474746, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.21807822327030804, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.49273496855060295, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0683566835150473, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.821934393481584, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 6.829822397638979, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3236102872673636, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.056118584788766, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7913131013249906, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.250403482846435, enabled: true}
  - id: 171
    best_fitness: 10
    last_improved: 86
    created: 85
    members: [9916, 9917, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9937, 9938, 9939]
    representative:
      id: 9888
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9602171584126156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.295012245685053, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.8196879517609625, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6324942455592732, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2134578000582784, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.778143371932349, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.69622251882677, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.7836230650344396, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.19908866741153067, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.280459452282399, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.037159885815383, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.87404169715363, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0211698482281524, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.09648342833436596, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.018373717136125, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.4435829884075682, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3027546744217263, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.833438376952529, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.37305755949215724, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.646791991506647, enabled: true}
  - id: 189
    best_fitness: 10
    last_improved: 95
    created: 95
    members: [9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977]
    representative:
      id: 9838
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.0657196029913782, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.3392071812245203, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.6849986316838845, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1709270363915572, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.716665832752433, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.9387876780900313, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2737093084697084, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.41839383189244844, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3196819115007967, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.420552423999981, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.226248257714376, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.275723587379558, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.6403178247147725, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3548203170038646, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1305761019872742, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0416066780377942, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5781326519104706, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4403048707137214, enabled: true}
  - id: 194
    best_fitness: 4.992155354079573
    last_improved: 98
    created: 96
    members: [9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9221947472920156, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9974460229267619, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.558387971153719, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0513268553031916, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.40851332847239213, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2136072618847097, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.8880716435132987, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.729393431273589, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3197771287030038, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8820127842372063, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.22004724042010348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8038269848730072, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7884007239016007, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5824235086549465, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -7.276872988249709, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0035910577498457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3294006446706965, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.47062105810962906, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4577956105973495, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.0902361076948535, enabled: true}
  - id: 199
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9918, 9936]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8711221603879895, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.16327080734986643, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 5.8943683631274695, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0149282109010425, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.23712680667688057, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0768702055738721, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4771936954032704, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.05564973028954956, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2226049125732126, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2696245261562463, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.8512370616944287, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3405391400054247, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7637671767281787, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4552522550069864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.596308381553129, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5876219991090523, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7381879926719324, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8071314970673742, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.7216389451131735, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9851603814403469, enabled: true}
  - id: 200
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9951, 9963]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.90923324637944, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1341490821900218, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.65145217853683, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0045212207224866185, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.302259294586155, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.726129394334931, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.1632677769581385, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9239889628338576, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7853252202419718, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4906856947295754, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.1504478267581297, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8536971523258661, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7098487287853217, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.21156131957820135, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3377648832650537, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3455744291542311, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2703596195390678, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.000621568098324, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9417015170852716, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.709596513384822, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1864
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8420608560656806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20456612798037657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.619982329861857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2719194141425551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5865856903634412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6955461413751809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008313257689002054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4490196759152021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.548766496808675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6905890053966917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6892736871466474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5166899045249547, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5611321363639603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4404458210493472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3863479987084735, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2546942451587453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1281301933173142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0205364356310898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1470398703474012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.029446873047178142, enabled: true}
history:
  - [0, 0.5177009413771599, 0.010842294693602296, 0.06592557466812977, 0, 91, 3, 6, 20, 0]
  - [1, 0.6263127718636136, 0.015538485153836316, 0.08967171887094516, 0, 109, 2, 6, 20, 0]
  - [2, 8.483033559696187, 0.18023862970390817, 0.9490841112084077, 0, 294, 2, 6, 20, 0]
  - [3, 8.483033559696187, 0.26837993643992536, 1.1078683092585764, 0, 300, 1, 6, 20, 0]
  - [4, 8.483033559696187, 0.1732250917878118, 0.9050430394689344, 0, 400, 1, 6, 20, 0]
  - [5, 8.483033559696187, 0.13259827530282275, 0.8628340411653231, 0, 500, 2, 6, 20, 0]
  - [6, 8.483033559696187, 0.2018027536271553, 0.948514501928602, 0, 600, 3, 6, 20, 0]
  - [7, 8.483033559696187, 0.23177463851983596, 1.0517706575384322, 0, 700, 2, 6, 20, 0]
  - [8, 8.483033559696187, 0.35078484227409795, 1.2641518010014718, 0, 800, 4, 6, 20, 0]
  - [9, 8.483033559696187, 0.26462924697930706, 1.1210185755483966, 0, 900, 6, 6, 20, 0]
  - [10, 8.483033559696187, 0.30281925693915973, 1.0850257469098281, 0, 1000, 2, 6, 20, 0]
  - [11, 8.483033559696187, 0.4125885025556299, 1.2619114571686252, 0, 1100, 5, 6, 20, 0]
  - [12, 8.483033559696187, 0.5337628203165103, 1.3506926109278723, 0, 1200, 5, 6, 20, 0]
  - [13, 8.483033559696187, 0.5025154346957393, 1.5538910915112987, 0, 1300, 4, 6, 20.01, 0.01]
  - [14, 8.483033559696187, 0.642985615209249, 1.7657421292608655, 0, 1400, 5, 6, 20.01, 0.01]
  - [15, 8.483033559696187, 0.48824365686298576, 1.441224321067854, 0, 1500, 3, 6, 20, 0]
  - [16, 9.522146947308329, 0.6720572286465858, 1.6755540979078514, 0, 1687, 4, 6, 20, 0]
  - [17, 9.522146947308329, 0.8166216601397016, 1.9197458748251899, 0, 1727, 6, 6, 20, 0]
  - [18, 10, 0.7848139313105567, 2.1194812530132583, 0, 1864, 7, 6, 20, 0]
  - [19, 10, 0.9997638426595081, 2.253563400343665, 0, 1931, 6, 6, 20, 0]
  - [20, 10, 1.0011697132785136, 1.813117116689762, 0, 2031, 7, 6, 20, 0]
  - [21, 10, 1.4663850163033378, 2.330892478222803, 0, 2114, 4, 6, 20, 0]
  - [22, 10, 0.9525274398391079, 2.1611546890921565, 0, 2218, 5, 6, 20, 0]
  - [23, 10, 0.852539667602936, 2.023905029677132, 0, 2331, 6, 6, 20, 0]
  - [24, 10, 1.0521483542358214, 2.006262825339205, 0, 2422, 7, 6, 20, 0]
  - [25, 10, 0.8505824200733643, 1.8843839349661788, 0, 2517, 5, 6, 20.01, 0.01]
  - [26, 10, 0.6811055944213207, 1.8797854715943063, 0, 2626, 7, 6, 20, 0]
  - [27, 10, 0.8354695445429146, 2.2213429767740385, 0, 2718, 8, 6, 20, 0]
  - [28, 10, 1.2000911833536096, 2.3131911639349334, 0, 2819, 4, 6, 20, 0]
  - [29, 10, 0.8876160780510305, 2.0942336004539697, 0, 2931, 6, 6, 20, 0]
  - [30, 10, 1.173291085686212, 2.3036594006639706, 0, 3014, 7, 6, 20, 0]
  - [31, 10, 1.297087134425006, 2.4408753745318235, 0, 3139, 4, 6, 20, 0]
  - [32, 10, 1.637163671760101, 2.628767010632192, 0, 3237, 5, 6, 20, 0]
  - [33, 10, 1.9229505302044343, 3.0451369879005763, 0, 3300, 7, 6, 20.01, 0.01]
  - [34, 10, 1.706486111391053, 2.916079015651512, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.4175565556391438, 2.7594516993470957, 0, 3500, 8, 6, 20, 0]
  - [36, 10, 1.7642431979198694, 3.0555955868571703, 0, 3600, 9, 6, 20.01, 0.01]
  - [37, 10, 1.6147886368574114, 2.9172939489363867, 0, 3700, 9, 6, 20, 0]
  - [38, 10, 1.8305075705067773, 3.0178699430463767, 0, 3800, 9, 6, 20.01, 0.01]
  - [39, 10, 1.6721231565811947, 2.9232349588759474, 0, 3900, 10, 6, 20.32, 0.32]
  - [40, 10, 2.1538516178486145, 3.4410823834746562, 0, 4000, 8, 6, 20.08, 0.1]
  - [41, 10, 1.8028040275456854, 3.0438857133501784, 0, 4100, 7, 6, 20.09, 0.09]
  - [42, 10, 1.931244782191502, 3.32939166712685, 0, 4200, 9, 6, 20.01, 0.04]
  - [43, 10, 2.5745435381448463, 3.7700983191107995, 0, 4300, 9, 6, 20.01, 0.03]
  - [44, 10, 1.5722038150981106, 3.0085891970728755, 0, 4427, 8, 6, 20.1, 0.1]
  - [45, 10, 1.7614579478908836, 3.2716640624166407, 0, 4516, 9, 6, 20, 0]
  - [46, 10, 1.9886460976620475, 3.071054488835078, 0, 4619, 9, 6, 20, 0]
  - [47, 10, 1.84011046047127, 3.3031798662008356, 0, 4717, 11, 6, 20, 0]
  - [48, 10, 1.9726125904905252, 3.393198333493951, 0, 4814, 7, 6, 20, 0]
  - [49, 10, 2.106932304153677, 3.658699547723746, 0, 4921, 8, 6, 20, 0]
  - [50, 10, 1.6762039474682167, 3.3402590298678434, 0, 5000, 10, 6, 20, 0]
  - [51, 10, 2.2548209619028867, 3.706351841142833, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.6781137902810805, 3.275339143096255, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.4668478929828692, 2.9032398233904053, 0, 5300, 6, 6, 20, 0]
  - [54, 10, 1.2229384040473865, 2.801232824370555, 0, 5400, 4, 6, 20, 0]
  - [55, 10, 1.1795371864455757, 2.6576227042375025, 0, 5500, 3, 6, 20, 0]
  - [56, 10, 1.593700466719302, 2.9865344663483544, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 1.7225746907006398, 3.0042950919746043, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.373908337829432, 2.963652024025349, 0, 5800, 6, 6, 20.01, 0.01]
  - [59, 10, 0.900262299447464, 2.3242839012103964, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.7092877989731567, 2.107207888857913, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 0.9371514967766517, 2.249457037250243, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.6744430354953992, 2.669483111149252, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.3855560687324444, 2.5249789765152366, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.2472959082419157, 2.4467382547802274, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 1.3174997125507237, 2.3932273682879455, 0, 6500, 9, 6, 20, 0]
  - [66, 10, 1.4784077482112326, 2.4149780964726597, 0, 6608, 8, 6, 20, 0]
  - [67, 10, 1.230029256802372, 2.2300051785509765, 0, 6719, 5, 6, 20, 0]
  - [68, 10, 1.173199832681141, 2.3658770231278328, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.0984257427253663, 2.2444188039358464, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.2605944948184271, 2.5228275967928537, 0, 7000, 10, 6, 20, 0]
  - [71, 10, 1.6747588855123197, 2.849806983462593, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.5667736809923307, 2.74895589017604, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 1.768977996812209, 2.902359460994186, 0, 7300, 8, 6, 20.01, 0.01]
  - [74, 10, 1.824280392869818, 2.8941096665974952, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.7360738038350154, 2.685009441003988, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.005180871824193, 2.9953789130484836, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7547549864083447, 2.772170490122702, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.4157539336518083, 2.558453917486913, 0, 7813, 10, 6, 20, 0]
  - [79, 10, 2.1100176234800414, 3.0205921709477184, 0, 7933, 10, 6, 20, 0]
  - [80, 10, 2.5233355592659836, 3.2752951794159775, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 2.5834210990831297, 3.2424973430767583, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 2.6655130644669858, 3.412188334583012, 0, 8208, 9, 6, 20, 0]
  - [83, 10, 2.323127316641119, 3.1103917651793602, 0, 8306, 10, 6, 20, 0]
  - [84, 10, 2.0977453104592594, 3.385300584450227, 0, 8400, 10, 6, 20, 0]
  - [85, 10, 2.17936123283104, 3.3759742785938878, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.6366352174157526, 3.4283563957524366, 0, 8600, 6, 6, 20.01, 0.01]
  - [87, 10, 1.564080516937299, 2.8453981267910575, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 1.3018535580143171, 2.9257018773336605, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 1.4466127506565147, 2.8050859605512093, 0, 8900, 7, 6, 20, 0]
  - [90, 10, 2.1585254359538184, 3.4250024205323046, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.8442347894793647, 3.0874044823894424, 0, 9123, 9, 6, 20, 0]
  - [92, 10, 2.4385660246136425, 3.478960220812796, 0, 9210, 7, 6, 20, 0]
  - [93, 10, 2.6356123172449544, 3.616009272461931, 0, 9316, 7, 6, 20, 0]
  - [94, 10, 1.974051269123441, 3.230535864159305, 0, 9416, 9, 6, 20, 0]
  - [95, 10, 2.0577546502790316, 2.9552617072246745, 0, 9522, 10, 6, 20.01, 0.01]
  - [96, 10, 1.833721155009428, 3.008060601829848, 0, 9663, 9, 6, 20, 0]
  - [97, 10, 2.5949573729255344, 3.391349566409049, 0, 9732, 11, 6, 20, 0]
  - [98, 10, 1.9597241537538341, 2.9195163096248145, 0, 9825, 6, 6, 20, 0]
# checksum fnv1a64 deed58b4e00d06a3
