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

rng: 10535095518034804200 1485205049814109660 1058922064781294315 9718018901355042765 4185353383240240630 3037138598744177437 13531870576157402964 16082593548349493944 1159687566242474710 5945101858864458125 18350249752794016882 5624288951710813742 13688994796748225664 3416977929653463796 15043135029880121008 6535588411013516817 14122530737363547704 15880728876076123168 17987701130139158715 5868996266276848178 6458188440707910359 18127529546398773496 9778795376638607171 8213830298051154901 13462605169895663195 10832405266908716173 16367577576328577980 9844645728261183390 16102394991166208879 17789731069945646784 18025761817461214053 5766201206998999803 11890170971913680081 8975741528904422710 16159441383649999515 5418234355720058864 5777799247091952912 8737454625549704090 550651612672740147 14418572704288762271 3426928402188616123 6313326574494872757 16877035473127139647 15363384594209036160 4628097976994713674 2453572275246615818 8972239235476349023 8316375273165330396 8004833538046539347 2006309760234789938 4636134794092265886 18250030408504906344 5182148909893738329 1946450406104900739 14257343131041334395 14119216414656059285 15156453042733836728 2487617832065519416 9007960907273206407 5841668520560154616 13702499428562054481 2752357333360427552 5165690275491818481 8730707130788149153 16461924548690790358 3333233089835181767 12377068572608300726 1209080226768154967 3204858817917620744 7442720952977960090 1923123059593135172 8970429995291444929 12360272253943858271 14593896070425543392 10979266522608032443 16267031817988449662 4330688105511005135 7947887118728535088 11537042203228692155 13657016091559432912 573761856318849742 1576792042892533460 8336693616940620082 13880565365582401775 10890245507194806700 15548319361322971011 13951168410359742496 13577657962968397271 18310479943622835419 11793147895294360921 5050803695956354491 7167749333048638326 10446326617587407646 1545636384203093620 5376579336831949654 5416754381549451320 7804088724172605535 9146834491562492968 10557905545692600938 3948310747486702305 8941517083182047443 13992140463911607977 11005454358967692323 13746781811003048127 12505244067860468497 16449801495895372957 12815824970859862935 17516575101299794722 4394916097052227120 9208489150686290025 10640062870359570558 4837256043640479370 7948863397240202652 1806219883728189582 8122795634212640621 8701901690904906515 17552264010704475748 4969743593662873276 18307816973480035259 14721170769883972808 17322286598884353764 15722556903116018755 18162197466023178368 5458340368456369026 11708730907960142316 14455362085558697008 13464170599642408154 17393890522332701003 14495641313763763871 863651069897771156 17355419179047525105 884880124599193352 17102655843146986943 651735535155367567 6547091216687127177 1504343260665106473 17804366884979678712 1453409562321557460 3508896577009641355 7878929482042857601 17124659200356092814 7945823503750104516 223324319079629762 13284731660248656134 4718924068349005283 14720859586224447431 9442301740387469441 4739904595412241839 9256848231246923255 5385156884314798002 727290844293117913 1376934221327719412 6165382223843706297 391684835104437154 13824276788129003637 4533454166893361128 14859633637799591934 17198652747870626456 10812636306824794098 4441597919407579076 16181922149408018975 9360419239622847159 9602691313454699685 15445713718292277462 12006300882743522723 12649141541514411997 15499507523696958399 4144113621927453613 6607839118096012182 2690615387304238129 1370718934876522996 69680443446984365 14673233257546090523 11597968388541134426 735333363124381044 16852429705562056998 1430877977828270773 9090885613823669962 15045969984569404241 7216724840824798342 9866462112189229712 2446616961773790410 8701090872064420777 14918539976098189712 8880763687252863039 17655222265039877046 6087918182823562767 8713994779270291998 9054336518759777431 6190414188211909399 17583101925820659212 11245438661993489202 18440110455416906988 10095848249868510955 3507259577627782396 10129244217453843347 9443665243888759046 460058001172284073 9508485445366531802 12664035196617935738 12018389123783401962 17924883647613125797 16138052558777035158 14401827478611052219 5329911236015784129 5831072259053171341 4912328235106337948 11469790465136906996 10612607416450948834 7516501011544489832 8451246963764065187 63633081656573750 3786272229248606074 6207687897929179002 3376495796735192844 3842464202456254701 16274870750362607198 17316095677326266309 11243253654673285723 8582539000159571039 10734889628200578784 8331935040096694904 505518224759733287 4068676287399450003 11731053091193523981 15654414651391363964 1973049743137544787 8635165748597565431 2775779805359856006 18060387192902361298 10160542052894520528 4946447002087418020 13922725644540066343 2312326127318169981 8379832181633878691 7482061245422102592 5037381825033235976 2537259289102436236 5257471424870166271 155565856905522766 12625458248530763815 2911342497837650339 4975960940418550116 15780976994678714827 10380116110719667829 15977553860929749897 12171109327899522613 14628105906042315413 16281042024090681367 18288435592327792084 8547317223769864381 4902822711721950352 12285192474429909336 4666761806497067366 8454228332542316301 12378226150484530601 15167911455321772072 9329139079132891238 4887808343139941717 6162921426916963048 10993403019121725709 11265292708899226950 17488401794118080264 14054007298880205658 7135718890402613099 13954006120567047144 1281964096921171479 12349068084670388588 4675056461701764969 14578518157068630481 4811727047383284352 5502514243977346707 5026584526007968254 14922500099373491485 17144979450955846702 7513200945844634990 10468020701686315238 5975122678356404782 12530302924358792387 5651888968880591128 3326313025607313076 5564265807552836651 13483633553131999054 16075882769061377025 6252932960333718243 6760410390506887753 2414854217306500662 13916524319205854397 4498124504885679735 2531873772984826825 12013653806462670016 10041831674539287851 9308623167655754771 17713032653460789345 5471214325454257573 11473219934202795833 11230298636134727896 11606098144142979030 7482833555591355416 10151312281097946387 3519904670306664518 11020037078560646185 1460363494340495345 2593563030232479957 8131075898728610649 16070241333704724895 6747909965859524796 10691572081339892545 11308850907218143872 2996865373247675357 12493131792945381523 6530905336211204380 58
next_genome_id: 10000
next_species_id: 125
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 6, 21], [10, 6, 23]]
  splits: [[3, 6, 9], [4, 6, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17016066057720636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.96769123462395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.812994099972134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.377928694934974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8435861915596559, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23466746106306058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23876151084370134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6240906030851066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09063408457407218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7661850921668989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9895074069121529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.378303755373825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3237463188997254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6323668057120854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7284729300254702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17016066057720636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.031735835184645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8091660432106229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.812994099972134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8162361256456623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16402714025912588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.706593452185426, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.555194980110794, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7460176416915425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23876151084370134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1877026406149933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6627356415787131, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4741719104923744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.377928694934974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.834867365048783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23876151084370134, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6240906030851066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4251465277240096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17016066057720636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4484248597027665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7095722583783617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.409946605455414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6893923122903227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8680830852860324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6456953020973177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1407040046635473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.932674704847223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8987466630989582, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0909420955316187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3832869309841929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0471449317852861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6071806460695862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8571654788809122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8773805839944742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7411164185107066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7677012769740669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6410272599793854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37677431399743566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.666980382510542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17016066057720636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.626323850515924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5520215976908284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20895670663634525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.96769123462395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.812994099972134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.377928694934974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9973881001514406, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8909003165021455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6411154272658707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6240906030851066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34584876756409044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9739135362112097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.418291242012674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6475622969031108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16836135788296425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8469316607183628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.96769123462395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.812994099972134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.475453479630304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.681806127129904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0909420955316187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3136773731181422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7578761306764557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14975812162263769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5399960242511165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7808521327876234, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0803763527139054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9985326903487002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.056343954386405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7768141382532745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1862196390853534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.935289563293437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.441540628728453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3911600440319187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8820612805689111, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.026521095239712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04746053334777367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6297831317446226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.286504858955645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.02568022133453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4901913633319162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7465548984271503, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26302140326374623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7124797962283047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3026650665727395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8407989128256124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9524756443835503, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0170357776047863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3123863858214695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3261146159461163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9739135362112097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4484248597027665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49711907929329713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1166373598281446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2787204037563142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04050345492600782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0909420955316187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11891937260384326, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8797055678389132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.241665738814386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6984817980005877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.700275322826827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.644556977935541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31406730816020034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5544806197850336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7906584481369958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7922394292787178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05295443026670443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7544472635722097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9030485343646184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8835773620618963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.029023422133840668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12175146432062986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.783608612028485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4999898292225078, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5758721177113701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6230150625883893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17711440498057024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3438217979909908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46013979026607565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8395706848753623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7064181389649016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3666136842601782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7675136504372116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7074948122480829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.002164350724359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1232424972904076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1484787972599943, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09157690086135453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.644271996248696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6250162539014963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0449405231460025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.104795498943962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5925835864976617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1068887091642017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.060902011382819254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2696067710215524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3835390811896713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.06804430741766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1411154894714306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.064785273471628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24435243067733659, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4000484180282794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5229773126171553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7074948122480829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.263715147770291, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4017039349684771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.290283740123968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7762163785929116, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4551912402868687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0561854200873273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18495864406139106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6290852718686029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5351236473903971, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07631629068307644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2339403454008917, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3102468777798364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35417368237344776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7580523890123012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5737917029236574, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8703578434040042, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9302245414646895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08013002457643953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40954554598020654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38198725354363017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8359798218232765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.44081920603622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7074948122480829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13382556072066243, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6109997059614485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8448946892945195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.645916095281608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7074948122480829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26061878000907557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.877001677687345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49752177598281677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3718240332486355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3912545522130081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0775152932942757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7967287279281734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3571361943637359, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.553219453608543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3650368713921044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10355051078227845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7856943535476769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47103874730221995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45423548546471726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.388935344362393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5431797995373299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9276820227751383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0029873498425446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8461523142641438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13742137116053998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17163960829688127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.988866490735054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1470235227261753, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3948184547075773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2840450767763465, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3854420913918835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5695671147494303, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1900143751594907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45423548546471726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.897231460538128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0029873498425446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.712280691435979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9878593339232946, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9927436974279957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20767519082066538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0723679330082676, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12246498617964785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.119820116693338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5292691899767802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.045467251595679214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0774444882568712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6369990876257603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1623107434860884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5056832270010475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21455003842326476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.877001677687345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45423548546471726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34669774088037275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.897231460538128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0029873498425446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.712280691435979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6799867331992305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13742137116053998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6784823703781064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0775152932942757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17163960829688127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.695094564352555, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3644771201907722, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5158107027203003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20767519082066538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.04145276830503927, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.877001677687345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9705887950690182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45423548546471726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09522849674050565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0505795063460446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.897231460538128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.712280691435979, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8461523142641438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.13742137116053998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0775152932942757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17965410897388964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.365320306394998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20767519082066538, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2448213418365572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3763462496904957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2542323894293226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.242260735043162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7971063100377511, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.099796091951699, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7883497135744073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001707230805056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22192435079926537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.7282071723745935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6309050909741034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0945544546366262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33558892910909904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.982912473194897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4016258411735134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001707230805056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.291319114184884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1921969983826934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.359119525106396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32640248619805523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0556022195614645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3273283256442743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.152382414747521, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2206109188136522, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12823310893208373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8620839927000403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.227935519914023, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11648887186427843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05137105940396891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.967958591587405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36990348847744375, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32640248619805523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.462337550987003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6946754305313876, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3426853807427995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001707230805056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48264799433526784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1484709045967967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0945544546366262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33558892910909904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2448213418365572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5119575288078217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001707230805056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.291319114184884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9584785098240416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7243517027429656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2661712843705826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3226337351445467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8502124050892268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1011774306531192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.033645082282706296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2160484254134083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.1147299444649565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8723379344763291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.050794067547371924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3734194788605194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5866159261440405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2753908309869266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6262804660191055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8175435615912536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1627719158735534, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8541002724342137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2277808916100892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.016069777024257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2876782126558366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32640248619805523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8708113885474471, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5521380864089276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1371821638697894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4061559243347428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2037489435798143, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11648887186427843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4032634324941937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1372885164837467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00873628875840704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.600512009705573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2691622106956275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5342956912966579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17949430714165404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.496407779238742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.601363385234449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.89885017069208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6094637680282807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9346633149408548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33558892910909904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35082436224114555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2887982029968619, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2798293498158315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2748576304634738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.291319114184884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2876782126558366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0945544546366262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6486499045464205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.965030055073174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8060400901728844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.911205366894533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.030406781896724633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7069031947931392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0027986267826867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.291319114184884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5030527607503201, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7035002021810772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3885070479691382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3284902787201088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4532300767999538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4076338701122695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2230651067608388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0235181560925268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27603417257275864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1735677570502698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.334336720071157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2876782126558366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32640248619805523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45920950772414915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8203949311411596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8482015548688191, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001707230805056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.291319114184884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40584080725462834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9680027330719327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8113001133379917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8174200263385181, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5739056279121664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9468546006201934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10433377450550224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.0848370339206257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0945544546366262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.828014508498367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.083118513194438, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9657077521172284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1122721135517586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.22006644337077175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7494921001402237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8898507425018203, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5185752358164168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5402715141447028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5315498951522366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9242027678876735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8174224873467162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9202826152313963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.694695495492725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4783250884921805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5781919320328335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821547413157446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7713716465149149, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.486597351492124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5315498951522366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14539411667322022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0165751818624353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3299240565029071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9572137205788103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4702310737071276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17702726822121728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5361238085149189, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5665350595071086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0730880856078095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5315498951522366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6600481620971524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0165751818624353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7700291882799624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5226624140137254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3363887942642346, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15116462445194817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.204513028061374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2240389603665824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6068913698677185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5361238085149189, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03117805675793195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5935652831241143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.490453669034385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6407157651146096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2345073395674446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5315498951522366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.321634549621884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6600481620971524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35112544982025584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7035369433829985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.931563303921731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2127753420033802, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3535831184142697, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8512867649138776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.612200349216379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7713716465149149, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.699794187527134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.321634549621884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6600481620971524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.668369199778977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16526635222100727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6115257059799548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3299240565029071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3992778296338898, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5361238085149189, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0444141261071254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5402715141447028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5327137338007637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40311252129102815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6223433410935093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4735745803675193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38110862641202115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6206094462811858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8395985870383726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821547413157446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7008293418150835, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8951183954144296, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4645998012471337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0730880856078095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07652104369274586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025755105489075558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.321634549621884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8707317926109612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0165751818624353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02107595988102416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3299240565029071, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.204513028061374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.739226673181807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.979962828310577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2821547413157446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2441938239248174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1389114172059362, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.762685335469655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8223357789366733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4378684973849398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9567893956130888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3017388436949493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177170961848591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.102644861823122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.836488620457524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7319332977093109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2712498470243622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8741792271885186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3431783523484087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2163201530570578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4835457573287212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29094806674529816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28647642908800663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4357704709557509, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.762685335469655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.765798231341001, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4775747632300645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9889928467436391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9567893956130888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4825141483409618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3281688078556758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8590571091383008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.752752084632543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2889697458007312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32921725733550167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7711444883314023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2664185297325896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46706722494998143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6918901343329513, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.041851285929787596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08714176784774552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9753998221297795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.787286165684804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4357704709557509, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21350192451120698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8223357789366733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.163391744409279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177170961848591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.791633682085616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.366365035316253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7319332977093109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5282964008661463, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4346609864670331, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1958468798274478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7386350244006135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9102140276014468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9753998221297795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9582905796132746, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.762685335469655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8223357789366733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4378684973849398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9567893956130888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4082259566419768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177170961848591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.102644861823122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.836488620457524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7319332977093109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21569812460470006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8741792271885186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3431783523484087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2163201530570578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4835457573287212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29094806674529816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3646759836632969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4357704709557509, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307660426866839, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8663511099566423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4775747632300645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4378684973849398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9567893956130888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4825141483409618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5177170961848591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.563603200547639, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8361857345394303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7583446405957026, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1370145080071956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7711444883314023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2664185297325896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7386350244006135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2163201530570578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.041851285929787596, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08714176784774552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9753998221297795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.275652681676291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4357704709557509, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5263946494173437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.794966907416771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7310517342340762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47077040178561413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.363500040044695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.025879379165662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5235107216782477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.97425893666887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.580086249773256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.128513020676061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8913227260711776, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3358697215349671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.274783685645523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1897715934672008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1933055581812435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5435969910430601, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.293307142868944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09678673304679308, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5592580207165261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3825437285750564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37531127925071683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09459947397838708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3445660959014912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38661622408547003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.644805583569607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9500255278516871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5542472410945577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9166358896385046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02757913403898482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.734603870104375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5362991399628199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1726988562861812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9147432379487204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17646539757933172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9476477505834486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.884375470277263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9431364933648676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03843607049311111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3875717332487628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3717709081844476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5892906960645883, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.500243918227483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1991506434298493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.971881654654414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6194714973168727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.972372246018353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.1102013072409185, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07458033892775018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0650597897035174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0497492229117722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9093615032611042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.766218529825827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.570006359399828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.417246962108885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45439417197758536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4763727086739955, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3137000945121774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7445586448750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5143677035951427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.057949624784549236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09937979173554723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5020877951235069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.278569479884056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7984736672385373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7148074882888271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08483538252788048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.519635916940632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6885009847823207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46104554399599434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6640063223355461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48853712272334093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5908720367974195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5419529616958383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30355943981255606, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3202947773500886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0911116026670821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1055223100956596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6755708898907686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2152156094414053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6770631634377157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7562235476447583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33607950645680595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8497483046025733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.595737412501241, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.527730051250316, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34292324168895516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9452914309377991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.046357170349967225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3586869886171558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10098181812402707, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13494749398545913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4214411502751806, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0655322363397914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34725764881784804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8171416329781271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7824923345550275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9717594245750347, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4156427002685685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6506278822694688, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0872148165343651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.29421232293867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07580153468481005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13801352300312253, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5247056689988132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7236061653391177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9011013776393167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.113096544793739, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09733847903499648, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.609913327811619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12152087816392698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1871207789266014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34615864286728304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.0333704842367695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5439915006431635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08490992456993868, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9770573132213998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2307203068541468, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8864077668163164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7402299443232028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9339599792377965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9014196709470448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8296864667601982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4187560198682434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9456957540674384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2582687454844437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6215765426647402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05271825312362399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26557597968333013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9285166886674796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9806377538007403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.13455742584908, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8286536100156036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.743569765645977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3854240837433315, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19128109526700826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.60025964245642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4584894338537495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5207543503366265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8578347964332091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4072173732666079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.620169664451359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03014899208064424, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5353962892772748, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3013592658692206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5296272030170387, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.586156497831388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3972993832366092, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7071397690440233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4983171070632917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02691788552365154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26936919636161766, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5379720706083924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.768361902320068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2635230027116522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6272765437981571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.709080519496203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41373223157275574, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.217539464195174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3889286336490334, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1310420463930542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2859624321066563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7091518476357592, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3920601833889061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1921604396157535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32661405086660317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.060112504783270126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3530903877866625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.105525385334575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.248321365295999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9739135362112097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.4484248597027665, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7095722583783617, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.0909420955316187, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 75
    best_fitness: 10
    last_improved: 90
    created: 58
    members: [9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9927, 9928, 9968, 9970, 9971, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9820
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.009725199658143, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2057521299056364, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8126173798178636, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.1808489664020556, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7629751386028116, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.4625591979034773, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9102140276014468, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5382086949549654, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940]
    representative:
      id: 9827
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0644804170132847, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8241321108002353, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4268553049893077, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.27203632223493823, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.21854378431764748, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.1386520807314615, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1843482991171576, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.712280691435979, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.48770323538800386, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8461523142641438, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1951048793888252, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.652211499649849, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.0775152932942757, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.354493762150746, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.6673725230165455, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0632128853262106, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2589998683109138, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5026131389934698, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8364921345371079, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 97
    created: 88
    members: [9941, 9942, 9943, 9944, 9945, 9946, 9947, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957]
    representative:
      id: 9858
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.10406639304232301, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3293179564210547, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5141848579308679, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9543565234269311, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5839484059118023, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7653387011356092, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4495946919530889, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5738509339504704, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5150927535148097, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 115
    best_fitness: 8.002244892333254
    last_improved: 94
    created: 92
    members: [9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0730880856078095, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.40311252129102815, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.13019171462980939, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0165751818624353, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.682460111078148, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.38110862641202115, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3299240565029071, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.204513028061374, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2127753420033802, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2821547413157446, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4994048687219947, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5361238085149189, enabled: true}
  - id: 116
    best_fitness: 7.0370931530214
    last_improved: 94
    created: 93
    members: [9969, 9972]
    representative:
      id: 9887
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9507890804336866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8223357789366733, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4378684973849398, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8581128615650016, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2744899819559714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5177170961848591, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.14155426995516263, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 4.752752084632543, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7319332977093109, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5282964008661463, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3608427205872848, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7738411410470656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7386350244006135, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.388660243517444, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.952906034365827, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02073984292420729, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9753998221297795, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9582905796132746, enabled: true}
  - id: 123
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9926, 9929, 9930]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18495864406139106, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6290852718686029, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5351236473903971, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.07631629068307644, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2339403454008917, enabled: true}
  - id: 124
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9948, 9949, 9958]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.1011774306531192, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
champion:
  fitness: 10
  generation: 7
  genome:
    id: 754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37420563440534343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5320559631686548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9013666618025191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8462241067442124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9429476980624938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8250138575037524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1375309287032205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173902090707208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1489185333780614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7380063189208257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3008980360932956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36986805844258813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8901353438588369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4059874868537392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1742324192383066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09409097650341203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8339973771584268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.545498358197886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05262736796866305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5817994322336484, enabled: true}
history:
  - [0, 0.6056562956385017, 0.011343330960265591, 0.07912903149152113, 0, 17, 3, 6, 20, 0]
  - [1, 2.383029846888566, 0.03047790643156237, 0.24400808893141207, 0, 120, 5, 6, 20, 0]
  - [2, 7.949981850251241, 0.12411387791590198, 0.8292650974426159, 0, 238, 9, 6, 20, 0]
  - [3, 7.949981850251241, 0.31592843472340787, 1.1490914699383032, 0, 300, 6, 6, 20, 0]
  - [4, 7.949981850251241, 0.3683868184566961, 1.049640289112042, 0, 400, 5, 6, 20, 0]
  - [5, 8.375803246125079, 0.7108204296713196, 1.618380108323298, 0, 569, 7, 6, 20, 0]
  - [6, 9.941775568584704, 1.330737255583151, 2.330206349729627, 0, 618, 7, 6, 20, 0]
  - [7, 10, 1.2373711740235087, 2.3149224203345984, 0, 754, 7, 6, 20, 0]
  - [8, 10, 1.3528451932229293, 2.2989045627724005, 0, 819, 10, 6, 20, 0]
  - [9, 10, 1.305642462018635, 2.380667876521373, 0, 906, 7, 6, 20, 0]
  - [10, 10, 1.5337208855290962, 2.43282335611451, 0, 1018, 9, 6, 20, 0]
  - [11, 10, 1.517347195560626, 2.3938688529013654, 0, 1103, 8, 6, 20, 0]
  - [12, 10, 1.384925335554099, 2.319957748804451, 0, 1206, 8, 6, 20, 0]
  - [13, 10, 1.4100927421125204, 2.4349313440066593, 0, 1313, 8, 6, 20, 0]
  - [14, 10, 1.679927679344334, 2.5131250607578854, 0, 1425, 7, 6, 20, 0]
  - [15, 10, 1.8917430685014778, 2.9908520121373674, 0, 1508, 7, 6, 20, 0]
  - [16, 10, 1.9113203720326084, 2.9716135557494536, 0, 1617, 8, 6, 20, 0]
  - [17, 10, 2.080889976908941, 2.9598432428704298, 0, 1721, 10, 6, 20, 0]
  - [18, 10, 1.7645251701512918, 2.934796950002587, 0, 1809, 9, 6, 20, 0]
  - [19, 10, 2.0874783792374396, 2.9987315995388015, 0, 1917, 9, 6, 20, 0]
  - [20, 10, 1.814049068981456, 2.7798242586171082, 0, 2006, 9, 6, 20, 0]
  - [21, 10, 2.205206683043357, 3.202727266217841, 0, 2100, 8, 6, 20, 0]
  - [22, 10, 1.8692615025405122, 2.888142610088998, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.440889389485618, 2.6263380104996026, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.5916723306816527, 2.7325472744075876, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.432473525374181, 2.647771474411565, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 1.7086465205091914, 2.863891972058367, 0, 2600, 7, 6, 20.01, 0.01]
  - [27, 10, 1.9362227391674676, 3.0712490724670327, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.5910438537364247, 2.8974460991196196, 0, 2800, 10, 6, 20, 0]
  - [29, 10, 2.223386838311538, 3.325223339277341, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 2.1906986690744623, 3.085879758662196, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 2.3165306931057508, 3.0503245824096132, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 2.27613234819781, 3.2423960666178417, 0, 3214, 9, 6, 20, 0]
  - [33, 10, 2.102053860566156, 3.027766665313465, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 2.167138332430686, 3.0220949050836796, 0, 3401, 11, 6, 20, 0]
  - [35, 10, 2.196472510711844, 3.1720759247678756, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 2.633445316729979, 3.468047527127684, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 2.5883100134679125, 3.407080750982874, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 2.2255282775504255, 3.179918067655003, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 2.137243645391248, 3.302164555037428, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.3847306777331285, 3.2170670479202603, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 2.032416257625057, 3.0270052952257864, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.660563760468985, 2.8897637632701367, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.5339800415521725, 2.7009137101732836, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 2.1362908365869226, 3.123236217251371, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.3958818825645056, 2.497631933974579, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.6310616398418685, 2.8291457805344304, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 2.1537234386948665, 3.3953125546466003, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.9146576480679385, 3.262031708986289, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.9802940027435767, 3.1098067770721864, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 2.1470814054918845, 3.1191950689712904, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.5102611719803027, 2.894501941803769, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.6635450401350713, 2.8664087507516167, 0, 5200, 4, 6, 20, 0]
  - [53, 10, 1.9317814400879711, 3.2487879544306577, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.9491451971869034, 3.0305580999878137, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.8475527439454407, 3.047253832040535, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.931072122211663, 2.9566682344430633, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 1.5929204331326579, 2.7540788232233866, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 2.1690373458660175, 3.1602326727158654, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 2.2759745854536617, 3.2305201007391346, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.02927800631716, 3.018227270797292, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.5007823671381086, 2.697923961450162, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.6729374387717582, 2.8516133082168227, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.891987015049066, 2.8792053826990673, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.9760287958875322, 3.1353956251907507, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 1.6261362579018692, 2.779225830578508, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.4634389463407549, 2.5972172169337147, 0, 6600, 5, 6, 20.01, 0.01]
  - [67, 10, 1.609610284687607, 2.670444099436648, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 1.0429332056094724, 2.1274179072387502, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.566096294881923, 3.0719269822516826, 0, 6927, 8, 6, 20, 0]
  - [70, 10, 1.3527709065861953, 2.470952968375147, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.3228872133619498, 2.4951665183849188, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 2.1110479351470475, 3.0603325198680023, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.4524186529213745, 2.569310965356625, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 1.1673398811739124, 2.4885690602776367, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.7137982305396022, 2.5200439580319847, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.4351882335561124, 2.7438034396627367, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 0.9930894208321784, 2.1553776108669793, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.322810169687691, 2.3843894660214575, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 1.3437935454532859, 2.6301694414344285, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 2.068446362436595, 2.913220899303248, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 1.5704355064162052, 2.5624479488656915, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.5923092011811426, 2.9050817508499382, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7313068182632698, 2.757806891299682, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.908240497382096, 3.0471527743259244, 0, 8413, 9, 6, 20, 0]
  - [85, 10, 1.7112295234288295, 3.0427738665528055, 0, 8511, 8, 6, 20, 0]
  - [86, 10, 2.1528982689115934, 3.450626915324133, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.4179073983927553, 2.8365508953411447, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 1.4414067467726932, 2.8184778914244855, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.674425910615901, 2.920239524218423, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 1.9984722709694942, 3.11415468828845, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.951668931231475, 3.2282671685043236, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 1.6686005571555995, 2.768924201916919, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.4533692158640443, 2.7750091257907403, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.7602904595841289, 2.955995144328212, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 2.1609101239130424, 3.021663489274472, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.9607599250519325, 2.7897558451541538, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.3573755649081642, 2.650122402096982, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.4008505175381338, 2.6053883381100325, 0, 9800, 9, 6, 20, 0]
# checksum fnv1a64 8dd4222e4742a579
