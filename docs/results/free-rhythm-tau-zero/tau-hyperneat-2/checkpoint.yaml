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

rng: 3367374222432037583 4494177601557906778 14278488181105812558 9190301560104271513 11197730798849598240 3308787894058172545 12294696253451804168 2867851980909353498 3547710768715461488 17507157752190521785 17086965998427657725 5666613461595265472 4425293860234010461 6410377436709721083 18308498195501246301 7881298932193702874 2628886884214686770 8942018363333952160 1686597396025456837 18202723664784542256 8599216969674357036 15736799233921216363 4203775733741286871 7128959222606163073 9381414768837597086 11413349524346013183 17523245722040700701 11216160910350591937 1244703794374178211 6436629510216335508 16095030586291337119 10936599979307902420 1213667668549358903 1737268720762618002 6024398901565134316 569879965844611458 3330654150525222900 15261267936595320279 15630695838196726007 4314278004981462552 6945150040411206128 14927716656678098877 13068227984815822771 14946742818743908588 2820738788515348917 6776940527245535619 17034126197007045975 692448954477360719 11391226118743746503 9381073814787917912 17859706395783335746 14670678183212670190 17625423992756444174 8855398103092761226 16206797105133931128 15824060434144405037 405049881435250801 10032449719736341482 18115265372424807252 4571273178952912857 5977267020087216934 3011270299503136654 4086477442544875964 5923654151188273371 17720297393298023578 17622138196893750167 7186156068848344600 14176582536878451776 16433949622938601303 13385002421227990153 10634105918362939102 845547068563407533 3860745209734549638 5450387757472645060 13634552030671460428 14352442601405829970 10370099299346765774 8105622020654488546 13658705922567209777 10410638812263016015 1794252146379002983 13887969229258869298 9627203625815763043 4824654871403483867 12962582257093873659 3996786643743012778 17247124914699098688 15202621448665332237 29008050854440390 3232316776009240651 1887963540417138706 8150585383977403828 10811441346331003679 3443359087810877097 12433082903108888865 4102816005726583553 4337827716076380482 12416915296289528720 4076914248730768796 1934247470770874480 1317818865957924077 8706851394464162454 9114507891314883686 5618983349072300144 9291374701172267653 7049219377190650583 17906904440707591298 6452163371322077192 11437861135731497745 11171284408954840119 8712366841754448337 12643189547342651024 1594504335070983438 1533542391933159372 11629944411090958412 15649060292308318969 13150557224835283243 5149168449003502697 12440982466497187790 18193401555331643638 4814124943364295780 9922146974782255676 12767541441018232430 14157180332353700904 15209439501568327226 17466530639924163416 10505897399198838563 8837487289638609619 1222851468479920704 17092969346604372855 17115035874125265584 13929238422104157173 4936633620207854445 9874407538360259304 16250552657223953879 7280428046610180583 5115905117741470958 9795784817594879166 15149546992192783107 6715904062274828899 13816217007495636601 11512268662176255491 5482545660624715612 8148761068664880158 2331154591755970819 14540735273736158717 6044698648851063574 16484828913617446106 17929869681310910848 6813505176582307935 2879203476701806693 12730873241095025663 12324393558017373971 10512465556959237818 12720160287868003554 10982614616917755392 7715287762978693947 14050816553305901498 110233070975227119 4676548900914081076 4951939796189634912 9901869095805459769 3189580874029602402 12986309179734097197 79971085594346066 3575541957032574576 11682513477597766035 2149484504439606034 3155078804858707253 11763886395800690898 2433807054725288403 10610891693332630166 17660270240414747222 15761989826914337329 10285050263300264935 7713141155249834188 2526716845372399851 8314225753109123599 10543843304975187064 836505163669636227 1669307136197067266 5881638510822300541 8235782160344495765 1755015233372151487 2110942318612079497 9641974030722729632 9176850419935124179 3589215636275261035 13564790009529669200 12134531997897753302 10436592001337429093 16061981906148822021 6741638368697103883 12633126910680499743 4169049313682017525 523900713582435806 2554099021829834202 5464799509049925745 9948791935825532213 17165683505021096766 4347358700173061933 16659666892969897807 12348371362797116630 6867360143608531428 8968322972316534582 8775601667386319285 6436500151121801270 5143605488282718918 2568823213914940155 3434450836286388459 9945541802392052379 5798196035361805844 12803276534721647515 8908384882228531108 11750678078678320288 1533994764673811766 7064831336702170974 11284216460497716838 16005025265494927550 6247696790013787775 4736792262771607859 7034206503064885791 9599211299550590437 5974060469786719402 1235068956292310834 7162669557643953249 17129280822322439439 1544768252523444864 2573018182711448175 1938761179334201466 8833313027140132357 11790832268778640323 9411961944520207017 9105354469220683336 10493122802066416848 8843284963197139780 2929043966547661595 9194616523754658789 2471128203253468528 2471439132282718395 5924180449930397045 807547402341303330 12086249797802315256 13442174161822720570 16817696311588695407 10189575883123266210 1804417191224340215 14930186990677903276 11125523880064423147 13788917294160292799 495424701399731047 15253239600887004200 16532939967190079870 9406146454929549211 378783523090687830 9874486744027090644 7479363205756157346 12368476772992826831 2837659364148540295 6739340191987426455 14867085190455533736 17365192035313574583 2373971576105887686 6989090199356297635 13804889704296958194 9556591934848683290 3613846275838879310 9867058746359210862 873748804145315054 8190915502852182185 7760424119308792033 13704392120993007635 17478597438112828431 7411736562050361666 2289168628476587697 7468316188849623602 2950698015591395951 15138138676703859829 530920952793843662 15847751392245765689 10413864681534311130 1710548598966802272 17029911721077090829 399658499985707757 8184544161829848188 690343030011579580 903125520006643774 9707749344111632430 17231325249213000250 3889558953768930030 2501621024975206287 6008027425500323573 9622759183986939684 10775027101868186759 10399636734155307082 2388909653608839845 16780852059518914092 6765985403350274665 12008244013516251852 18437113104544163726 10364529187838121079 16020750851220103003 2266358323774625564 8535827275251932951 14533281981261676569 924589050149293111 18287282193925974108 245741790203464267 2820954188626775232 17195268214458678544 6067081512357489348 813794763054279310 62
next_genome_id: 10100
next_species_id: 141
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 8, 21], [10, 7, 23], [11, 8, 25]]
  splits: [[1, 8, 11], [3, 8, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6511452525153842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4639658832615152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29815722774143016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7929446717611297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08097254798257814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04657161196826365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.675518221884974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1347223141569485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4639658832615152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29815722774143016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.553577516012714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08097254798257814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17070720496866013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4179434920088565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17800224927791608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.338959042566352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7929446717611297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0158344438136795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1648840234386828, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1879036900823411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8556536058863633, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04657161196826365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.381041423638643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25160145207953777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5609305407466945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3283453414413372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06740834305910198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31280446481547736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7929446717611297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08097254798257814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1965936458767623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.24660897437464874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.675518221884974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5694003466519764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972877010934545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3865260805272783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5693591059888272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20845077245002594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6982030747533385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1879036900823411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5999468001560668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7820088536438475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.071412466476063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6370034567441771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6206882828123366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3735434901767557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7048583615250437, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.180724968034454, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.034067315263802356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1879036900823411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6367906831596897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0188274554222734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7235810695337671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4639658832615152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2107755742397348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2099241061076045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2814029593436937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17480115378630945, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7820088536438475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09673238745660517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7709471928287526, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0601338018530466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23194222462969982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6370034567441771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48443134878939476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7022588521709503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2098644465696846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2814029593436937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1879036900823411, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7820088536438475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6370034567441771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.445433374808567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3816966463430419, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12993605035970712, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.437061915734825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.60154721050725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7820088536438475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19830955561720326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9398588837536641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38467286253949484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029142384341268146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6958324541049223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4639658832615152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20845077245002594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7929446717611297, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930321925776971, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3979331273431579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.151788945643492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3371518154641188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.011502480024528285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29612849214849035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33064102795535943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3550522110951215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.373435010711736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.017013120167080342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.266852268225014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08097254798257814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04657161196826365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2216402186275952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2676497277437506, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20278723589803965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9184438448596013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306516292267208, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6370034567441771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.445433374808567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20845077245002594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6195057956299332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2814029593436937, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49333945149154046, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.65830687612062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1862844763560287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7820088536438475, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33857247261389334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.49185079631262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.055916617730057794, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6511452525153842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7667224079414339, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26230318849023826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0266215954583933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29815722774143016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.095956686750119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11422532730580331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.687174553319184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3430250593545958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19323477602028086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05605752531187069, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.675518221884974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004648702071647609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.983781439281014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9268838284705935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07163426734827973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.566152091365134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.163500438673298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.353061774240068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6113663286131347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0760623532809115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5677987688243903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08661827909853065, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6126074387788816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.515460432782853, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22568700230011016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7028036432889004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8002115438192358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7537831532264659, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21856818920601095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.566152091365134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.543434300738471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5095112733551163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9966389642075795, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.006185565166055063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8563274687636675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36392207844587615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03448759207405375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7129735359371694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4690918249145049, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21651945149272275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9042845778175899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013656069021147382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08580145261866323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0401175654039136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08489697335279756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.30310354510342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.983781439281014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3406031489830026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5677987688243903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1634959231955546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.715582709212708, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2644598411847877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6716096306313402, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.23113494893703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9698765428418117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.455931380213724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.213601367704807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21856818920601095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.019290913276906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.484616380266982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5095112733551163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504527494146358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2454940141182237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13529354185011916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2015751979135916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.167712512473329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.581218936919415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.200419753369786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7102776670465094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09728037448983418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1701222670960801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0401175654039136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3684067987411974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2678478995330464, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8315561869238226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.812900045727325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8233743096469415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0020685485309488993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7129735359371694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.071156922143606, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.30454669313135807, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0401175654039136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.566152091365134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3698773071678843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.945902400178542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42089180751139027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9148984258724493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5832330219516767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03448759207405375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0909540536069413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.875632100291208, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9391475094019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9776534542999499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2644598411847877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7028036432889004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1231319583770118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5411016343146478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7090209749982224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4446523769051314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09281594723509248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2509560555304772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7172370425126319, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8572468939791273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20740020783390542, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22568700230011016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.732460284541653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8002115438192358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.083824351043315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.353061774240068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0760623532809115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09281594723509248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.146209165487856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28719618412934567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941462293422099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39852663249041453, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5605154501076985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058038740734199, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9780239367082715, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8002115438192358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2329782743847133, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.983781439281014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.888852364763488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34471682629630435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9268838284705935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3904607652522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07742604874923109, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20824335149603554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1226065749688956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9457425921993763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.019863244997827656, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28481458737628723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.536763602921229, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.484616380266982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.473177269117263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.881742868951341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13529354185011916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41962491936795854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4037809162614983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3177467335058482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2001311116181761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.43106241778612264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.449915493585301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.524520047843009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5412087609275668, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43244489290885957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3463272466440952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6919157497597122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3563842736062183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5464866228728282, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5777592847089967, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1451018653299485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5401749578723614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8329901782184903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0798440925218573, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.983781439281014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09281594723509248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2509560555304772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9268838284705935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1285330859617847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.027482105619381234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8002115438192358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2329782743847133, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.412428420325423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35496205988902174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.524520047843009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22937382555827568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0384285829319422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1150910379952708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0020685485309488993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2731937850788586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.167712512473329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013656069021147382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4045733220647457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09992759845742305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2678478995330464, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22712046742555295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.346140345571571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.492316481053997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6400548757167996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7311454233749586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03448759207405375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6126074387788816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1367739730078592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2644598411847877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5080122377574644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9840975364305802, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.566152091365134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8866514473251856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9338729229215534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3270612985733045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0649519039285704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5161299264661046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9666431261727758, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03448759207405375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7129735359371694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.167712512473329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2531438519958372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5379747391678271, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2644598411847877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.220132705658146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7028036432889004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.47388735742479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.353061774240068, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2096763282694294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.654885678890192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09281594723509248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18039007466680274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2509560555304772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7172370425126319, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7007712459613995, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16946381978405897, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3952981612718096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22568700230011016, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10640337042709316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1390083010912884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2660972964454804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11347422794703106, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.055654023294434696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.858864316041457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.983781439281014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5095112733551163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5670228672051737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06354288468794989, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12252133741677496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0020685485309488993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9268838284705935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.167712512473329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2692733383014617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48235764880025767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1701222670960801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4741515667698164, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08489697335279756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.266387145518651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3298830014547023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9581183115238433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5025970015984624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3312359850520896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6228983486654753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.244235095617402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6536688550239027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.737780329437576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.013819716448518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166544336046822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5801555261193517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40919580988964654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1406012881930159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03928459646045834, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7283888492290909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.251178700127646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.966866105492945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1143069469711806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08353393447104511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.692655144580815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2324067904928701, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4634511803838792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4764710362707774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.536043287960858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8851606780191872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12810475577575864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14302196893518848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8338257974609523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19487313432096662, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8887627290208497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.38819285957596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3120971072636824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38164352443514726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37302951795495765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7688603437037075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5006220373339012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0389166921040496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1018688597892128, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.013819716448518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0113095086072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15276264122720096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3905403053648202, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.018494061380503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.163724911214636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.539483653346793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1584986667971442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7833442006864708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36492721015596086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4597086897264766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9581183115238433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7429499240207624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5025970015984624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5243807864011463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8578686049836692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1263738980334943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1584986667971442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7367348850308836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4434598959840803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36492721015596086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4634511803838792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8664359331805271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.834818113442266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6778728324162584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.26293604982077423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12810475577575864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14302196893518848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8338257974609523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2771363294961088, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.082868158407953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.957666516003489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.233255054676837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1584986667971442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9331400668340255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36492721015596086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.19904974143269, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8664359331805271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.005575738373815642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8851606780191872, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12810475577575864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14302196893518848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8338257974609523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4641025816826053, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.885013374681665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5283351445616167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.614144551801755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.014384223420911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.652737780550464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8354308179056062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36492721015596086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4634511803838792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8664359331805271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7116046588295261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7599624230939683, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12791907660297025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14302196893518848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.980812008585219, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2771234831967775, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8887627290208497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6228983486654753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37302951795495765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7971921595342571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6432218249367387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2941957648879297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6987858028857572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03928459646045834, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.266387145518651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9372572737633091, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0981321102613093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4427447130731147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7185791193488317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6536688550239027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.584282758454038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0026466740789503618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7404086537399003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.035614581428461856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8321198377727352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8423785584573653, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5712102264819507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.38819285957596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.233255054676837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16190749672827648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7613876869752119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4985183300537657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3833155393853434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8927699041725428, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2464972933462972, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8431664876534852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5913601817685354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.68795223224877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.254930281856917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9847843762044352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03287545038790829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5896799453819833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3905403053648202, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8887627290208497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6228983486654753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.60526259351066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0951753561837805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37302951795495765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46075699884106236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7404086537399003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5025970015984624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03928459646045834, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5591924692815677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8578686049836692, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7126596808762764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0747982845333044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9425348279093699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8927699041725428, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758141085522194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8431664876534852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29169132896056826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.83956449625323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12810475577575864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9847843762044352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03287545038790829, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.319596063891045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19487313432096662, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5591924692815677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.38819285957596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.964054655533358, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0173378579307375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0141888893119528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39408547729170706, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7613876869752119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4985183300537657, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3807808940826711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8927699041725428, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758141085522194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8431664876534852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.013819716448518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9166544336046822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7104738936084778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07447676087718474, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9847843762044352, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03199021742526931, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1406012881930159, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3905403053648202, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.266387145518651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3298830014547023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1692584803046975, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46963849381714157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.879973558671765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1939730473424515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9581183115238433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3323684158319358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03616109717763716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2902625404453778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.400860109959653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4485071368262887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9223148804251413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.0228492253349275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2109919713335972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9581183115238433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.3233146010164183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6220590103672803, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9640300861271254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5162196142814091, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3993650660149437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3298830014547023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9190626273950493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0824181975002096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9091795195353226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.5595799311539067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.46545048618907636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5086160887277038, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8887627290208497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3298830014547023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.651948087316575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.026730087768166266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6210391609835835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5681621061560955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9575467106874077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.2449015824118543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5025970015984624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.728693248853231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9413298712011198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03928459646045834, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.432710060660255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18201678734563068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4344544667304169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9740187707850714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.874153364989073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9705051551424553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38700752839953834, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.432710060660255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18201678734563068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.436605230162187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.805227642162503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.342340130764652, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7650358509942192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.186623591577599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47740692574449817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37477218114174027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02106854298365491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.748650258130964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5859409774876405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3419615688038813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41966564031053943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.436605230162187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2546342422383665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.805227642162503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0894692215635926, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20779808480158657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1098411346917247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37928835652904147, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18201678734563068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9346642626276354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7484964495369612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.168432156939108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.954983230717469, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07969245163713637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6568704026228588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8832354059492777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26072805252218056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18201678734563068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.7258683448585455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4344544667304169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -4.0876174695119385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06827020680455376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11012233166720176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0044905568517843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8049809294797101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24665375917591348, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7003563740247576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6312462293077588, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.263751025554576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.600107496434207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05177975691775938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18446933184702102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.145177254397968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1235136406318584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9200539572045366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7003563740247576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8186900673173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.298937564771571, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.600107496434207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6264328675352469, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7650358509942192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.244016506988401, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5828248541564048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023109847975406828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1021047874397697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03582903176561566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.748650258130964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4255193935764361, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3419615688038813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.1522492019758035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.436605230162187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2546342422383665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.805227642162503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0894692215635926, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7650358509942192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8919921920849385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47740692574449817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02106854298365491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27366660637813944, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5859409774876405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3419615688038813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.436605230162187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2546342422383665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.652631164547136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19484609957288557, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.823745201977782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8667588791950791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5728198358630525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4545714233065361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7003563740247576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0778795472261158, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.8591726148960515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4344544667304169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0773081349275992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7650358509942192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8654537902612613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3652164485149476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4400879264008578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.432710060660255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8042924486652694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4344544667304169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2546342422383665, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5160133502757713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.805227642162503, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.097094471959062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.976099268303416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0827031981053184, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1398695383722361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0263475353251306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.432710060660255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8186900673173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4344544667304169, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.788616401046527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.097094471959062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.186623591577599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.823745201977782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.020218176592931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8336794732486579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5399885164982715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2210470501008026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28134310314781596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7003563740247576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8186900673173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5859409774876405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.436605230162187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7831802741699325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43464496284966914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8495625368185515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6648933944289972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33500715479772225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.020218176592931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5514820723967878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1398695383722361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9516605550761809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7003563740247576, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8186900673173797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8995107277797114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9184709071630233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1574067778618509, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8513770630834818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4723823566520109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.622581918032062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1685365283469784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.728299380930979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5243432080463379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9007948218760767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.018868474427934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.728299380930979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1961869258817395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6578404119641824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.143246135850049, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33858785845317185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5787038104896687, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5976808209958215, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7371949705727001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7042248183182123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0747229441738038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06602516544970594, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.322956778035339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0266015460425317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5602951940994307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6662062685208993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39589846510721327, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32761151305097863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9447312037614093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.010722792904181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6394123238968441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.112433741918673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13001338930875783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.020830757448299764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1685365283469784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8925935738647413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9691102922928484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5301181477385355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.52548802878183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5193250124063702, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6839862717123886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11201976653934809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23424897197869493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5152945226713075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953699845651235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1308597709853534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0747229441738038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40701362038742217, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3248391707426537, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9499712358124177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9026873332118275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39589846510721327, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4282963060377753, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41369219495687704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6983899919639258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.972358771639166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.347522872980269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1017128587769762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3295851335830392, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9499712358124177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6662062685208993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39589846510721327, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4878093537823922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1685365283469784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.880991538845033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2932246368364417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3614074390616744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5243432080463379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.0631264293942024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6219900896333731, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4503621602423611, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0521240107568075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7858142553433254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2300928234791235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3689620974909298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3994968707439859, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0014764068149344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.728299380930979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13271553259371455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.529126927444405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2194372307831862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18291794811894224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4583957591989125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3953053917915121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6619085694803877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9028393130210309, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40960110262408955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.850189602095708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.038747363138165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6658900256688551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.426658209917896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5751544464869455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9723066124817246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3222478915623066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.532841665858298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.557259688965112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3787221226292985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6962345219969863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18291794811894224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17813965767519147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5820184679787126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8816922130945692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19497631010022132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34846177894234165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.023697830071756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5806309412042185, enabled: true}
  - id: 10077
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0153972391389994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.371442218753363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5261372292141764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4045613089870239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.222690023817135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9122145306963876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1938504288626204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9854255636829203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4465430026259531, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4986726447945014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.522659423809266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12876639954883587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1332467332527614, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35736240235885064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6515199933241766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18291794811894224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09405619467740628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8827457793890305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8548257228806997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953699845651235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1163635101249114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9689327682815254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3895037023063666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.161590241662174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0230408375657245, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2025605215386768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7270793915182443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.271811559963715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965189602046576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18472897701080737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7153110174122497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5243432080463379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.728299380930979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.252848596326344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.347522872980269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6479893450989435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4719054618827538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.526266113304503, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.02918751685912313, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8563463590603566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6662062685208993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1130596213893966, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.415605070466421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0565515487840451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.347522872980269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.933744780217551, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1757649589140766, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9499712358124177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6662062685208993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5807954850854349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4407085366205745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8159202836049886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953699845651235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.347522872980269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.7136481751031973, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19416158192084942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13047925118406822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5243820927892708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5917782599756296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7791747808246313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39589846510721327, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2927023403273454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4673140420179476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.013818850980452435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9796654613532346, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3447768262470008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9282781856619047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5243432080463379, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2726772256117783, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8033054199298513, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4929952025674572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.953699845651235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5569221588159006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4100659931348662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7145449788005533, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8177619575780213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9082108043607093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9499712358124177, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5513374906127599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.342201737327526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.5197953199221117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0030630362153992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4482306876731537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22550469338992574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2656290111678914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18291794811894224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.676760997264581, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5666346460978631, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0343857979491762, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5959815029437376, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8116455416013575, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7996263078541359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1565179727983974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0857232995721997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8159202836049886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6316084548694447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0057392510582912, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18291794811894224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0200955187122434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8268882583728256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21096580755615824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3733008699582221, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6375981091613454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.695363508255044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4757205170902945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643161577692595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8883915426741783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6693580625473298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.138998318101819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9469015978984765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031164129835598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0532638263570964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.475155817918975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06529934971462595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.257634412553601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8184336602436046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24016283082313264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3410088897638496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5800184786605984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8252318400945235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.754095074258764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.695363508255044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1400035615070596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.643161577692595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5320762178754723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8883915426741783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7356425514767653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.138998318101819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1542782709230508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031164129835598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2015751979135916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1248261273997184, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10198766227398631, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9992594069681681, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8184336602436046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24016283082313264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3410088897638496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3372184239825605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8252318400945235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29610919079513287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.860090961297527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8561046598690691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26548552165456984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.584015638972487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5178975107502453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.365455292215823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13529354185011916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2169145187009873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14483471974106288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41120351460492044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.639175749686832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16769705583985084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16712751783561397, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2651223506636415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29466295849266655, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6152669534551355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -6.387414357730878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38353724436949943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.584015638972487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5178975107502453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.365455292215823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8198393113442257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13529354185011916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2169145187009873, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1776378443337145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.966844611008506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.435215299911274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23317483265915018, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1733390698485617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11916041947068992, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6716014477691716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.622029969943242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.609274321502102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9974273476292452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008623989690341977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2815316027006083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7656220022786435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.347980119532413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.88747043387296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8824321131057968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9981596832809667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0366315135015154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9819062780286905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3800354977035024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -4.107416134025573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.515396637366786, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3369512488401403, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.347980119532413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.406659740745466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6290653505633532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6645068028581571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9554574000249505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3841038503442533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.406659740745466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1262337054344576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24952918928777446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3493348373069962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1450502007522703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4267171349836216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.40978642966322, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3141377103314449, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1406415383748021, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.452356326845247, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.347980119532413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.406659740745466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4891964622427136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7543544319212507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008623989690341977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5384302793473799, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.446939577170928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.406659740745466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.301547509928679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5944135296072874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008623989690341977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.342957243251619, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.347980119532413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.619853490729236, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6620574389381648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008623989690341977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4579355740248519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4469597271946224, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
species:
  - id: 81
    best_fitness: 6.675930632699945
    last_improved: 96
    created: 63
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.16343133163830303, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.6511452525153842, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6017612888403052, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2216602686369664, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.33393403991950965, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4639658832615152, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.3333577387326727, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29815722774143016, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.882970279664405, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.918038099520771, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.753490271447646, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.1861503556717018, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08097254798257814, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.894190373580572, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.14084865850242578, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.04657161196826365, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.32316990257307376, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.5253436641531875, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8245801834232015, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.29001194280431325, enabled: true}
  - id: 94
    best_fitness: 10
    last_improved: 80
    created: 76
    members: [10021, 10025]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1598751859055454, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -4.303283340260804, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7309073459126667, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.2770630333071002, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3259731172077842, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.43121673442408937, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.04700154151147125, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1003456069684825, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6890473209958996, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6288764812892187, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.7653191573092921, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5765591203124156, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6435639812715324, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11326948922196839, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9196271351539352, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.1007593865795626, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.421526132551485, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2829093927743819, enabled: true}
  - id: 114
    best_fitness: 9.177783444852391
    last_improved: 97
    created: 87
    members: [10032, 10033, 10035, 10036, 10037, 10038, 10040, 10042, 10044, 10045, 10046, 10047, 10048]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.949051246242155, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8578686049836692, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.909557366918795, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.233255054676837, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.38164352443514726, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3360327234793947, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.377300830060781, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.0825093911849124, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0518628651531037, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.758141085522194, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8431664876534852, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3530456752902529, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.9166544336046822, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.33879048302579484, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07447676087718474, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9847843762044352, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.1006356896400096, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.1406012881930159, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3905403053648202, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 94
    created: 91
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1719838309313892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.928876839957569, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.24479967239228517, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.107435596388908, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4526885176201788, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.24437259637170705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9516605550761809, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2238130360874145, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0278553862372897, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.8375675255206168, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.012461189697275277, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.9408066999481486, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.917921941948423, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -4.4319714984340814, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.941990800863121, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.37781994690148024, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.25469740324894635, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.742535351318338, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3667587727419255, enabled: true}
  - id: 129
    best_fitness: 8.310458959534447
    last_improved: 95
    created: 95
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9327409700499438, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9717620824819458, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.0077650974550343, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.2584450388937287, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1949316275991284, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9518561342778993, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0265565758171955, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.2638758064277233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8653463441930582, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.774482247391982, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8762185620633469, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7282514011788073, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.7579505080819575, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8283186372973923, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.16223076094098526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9149265985955588, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.519087032207176, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6960566232276354, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.48941505363435933, enabled: true}
  - id: 130
    best_fitness: 0.6074491015512348
    last_improved: 98
    created: 97
    members: [10089, 10090]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6375981091613454, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.695363508255044, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1400035615070596, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.643161577692595, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8883915426741783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6693580625473298, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.138998318101819, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9469015978984765, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7031164129835598, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2015751979135916, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.1248261273997184, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10198766227398631, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.257634412553601, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8184336602436046, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.24016283082313264, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3410088897638496, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.129411306268709, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8252318400945235, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 132
    best_fitness: 3.983601238431887
    last_improved: 98
    created: 98
    members: [10013, 10014, 10016, 10017, 10018, 10019, 10020, 10022, 10023, 10026, 10030, 10031, 10091, 10092, 10095, 10098]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07195961505232171, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.126606000120318, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06101485951460006, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.584015638972487, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9278472811735774, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.20019578965074916, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1894952431038717, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.20932668801431803, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9579497863727285, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1776378443337145, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8088102264271981, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.1647287502395036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11326948922196839, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8435615021218479, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1733390698485617, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7259386269899429, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.11701161938640753, enabled: true}
  - id: 133
    best_fitness: 0.5487406244949208
    last_improved: 99
    created: 98
    members: [10093, 10094, 10096, 10097, 10099]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.347980119532413, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.406659740745466, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.6229004165996963, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4183561156198692, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.401428076425842, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3667077252389013, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.080194009775242, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9954811807781819, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1298190037892164, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.13009094896333329, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.224595805337653, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8804923288945502, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.008623989690341977, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -3.9058236424651254, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.201592786093146, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.19061447616322658, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.15693611689935064, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3496896442159474, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.661719911619581, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 138
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10015, 10024, 10027, 10028, 10029]
    representative:
      id: 10015
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.21856818920601095, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -5.566152091365134, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2640591089050925, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.543434300738471, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5095112733551163, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.9966389642075795, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.006185565166055063, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8563274687636675, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.36392207844587615, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.03448759207405375, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7129735359371694, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4690918249145049, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21651945149272275, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9042845778175899, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.6664642750602847, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.013656069021147382, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.08580145261866323, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.0401175654039136, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.08489697335279756, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.372118948264127, enabled: true}
  - id: 139
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10034, 10039, 10043, 10049]
    representative:
      id: 10034
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7283888492290909, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.251178700127646, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.966866105492945, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1143069469711806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.08353393447104511, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.21981816437158455, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.692655144580815, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.34558292446073996, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1248128650191607, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2324067904928701, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4634511803838792, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4764710362707774, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.536043287960858, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.8851606780191872, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.12810475577575864, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14302196893518848, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -3.284158172287743, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8338257974609523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.19487313432096662, enabled: true}
  - id: 140
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10041]
    representative:
      id: 10041
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.266387145518651, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9372572737633091, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.973253870478403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.0981321102613093, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4427447130731147, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7185791193488317, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.39843307627099744, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23131725436082023, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6536688550239027, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.584282758454038, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6479991294040792, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.0026466740789503618, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7404086537399003, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.2885248351760707, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6226468876402378, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.10297667900739085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.035614581428461856, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8321198377727352, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8423785584573653, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6456030092787578, enabled: true}
champion:
  fitness: 10
  generation: 39
  genome:
    id: 3907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5480290573293485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5695841303702361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21988213682366375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4808440191598274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44240878313706417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17996807547724247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1554671765054398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.606269793883967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6484247687029697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0723576806843105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29916575202021056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.039479571214519615, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2844594714687156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35091253383414944, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32495356564110783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9072903008339754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9703848596867863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.02040518020199164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8310518474579853, enabled: true}
history:
  - [0, 0.7538522368740072, 0.012926217783748613, 0.0915512231969569, 0, 67, 5, 6, 20, 0]
  - [1, 1.6834168723610898, 0.06548364858812276, 0.22551436478184866, 0, 194, 5, 6, 20, 0]
  - [2, 1.6898265817498626, 0.13803681486370156, 0.34224427084575704, 0, 258, 5, 6, 20, 0]
  - [3, 1.6898265817498626, 0.1642273785100332, 0.3416728236287027, 0, 300, 4, 6, 20, 0]
  - [4, 4.06365332411517, 0.2741967266620543, 0.5790531067001703, 0, 423, 4, 6, 20, 0]
  - [5, 4.06365332411517, 0.32940818922902, 0.6612430606597224, 0, 500, 5, 6, 20, 0]
  - [6, 4.06365332411517, 0.45358744577073407, 0.744344731002391, 0, 600, 6, 6, 20, 0]
  - [7, 4.06365332411517, 0.45940862696820434, 0.7431076495836553, 0, 700, 5, 6, 20, 0]
  - [8, 8.015666343801893, 0.616952866778577, 1.1294377707084657, 0, 856, 5, 6, 20, 0]
  - [9, 8.015666343801893, 0.5087874624577161, 1.032989995095133, 0, 924, 6, 6, 20, 0]
  - [10, 8.015666343801893, 0.44566940386153997, 1.0248129017477985, 0, 1031, 8, 6, 20, 0]
  - [11, 8.015666343801893, 0.517600135912157, 1.0424285883057745, 0, 1100, 5, 6, 20.01, 0.01]
  - [12, 8.015666343801893, 0.6258320786022228, 1.0666253101051937, 0, 1240, 8, 6, 20, 0]
  - [13, 8.015666343801893, 0.48799424440025724, 1.0499314566690452, 0, 1331, 3, 6, 20, 0]
  - [14, 8.015666343801893, 0.8003964303083129, 1.3283053050868014, 0, 1444, 4, 6, 20, 0]
  - [15, 8.015666343801893, 0.5539220412462531, 1.1101184148208505, 0, 1525, 6, 6, 20, 0]
  - [16, 8.015666343801893, 0.5986507534952754, 1.1378272004421952, 0, 1622, 8, 6, 20, 0]
  - [17, 8.015666343801893, 0.6485021744815874, 1.0991971620987953, 0, 1717, 9, 6, 20.01, 0.01]
  - [18, 8.015666343801893, 0.677438300623279, 1.2081340849102677, 0, 1819, 11, 6, 20, 0]
  - [19, 8.015666343801893, 0.7488756078142634, 1.2195207614623391, 0, 1905, 12, 6, 20, 0]
  - [20, 6.265848657772435, 0.6369452032012559, 1.1154260201279802, 0, 2060, 10, 6, 20, 0]
  - [21, 6.265848657772435, 0.6157338821129916, 1.0297516847104928, 0, 2108, 8, 6, 20, 0]
  - [22, 6.265848657772435, 0.5858991857050044, 0.9755352061527763, 0, 2212, 8, 6, 20, 0]
  - [23, 6.265848657772435, 0.7287795423242389, 1.0206550885768677, 0, 2310, 8, 6, 20, 0]
  - [24, 6.265848657772435, 0.6585375495944724, 0.9826564329903168, 0, 2404, 11, 6, 20, 0]
  - [25, 8.996310738868614, 0.6916053277845539, 1.2780045529943842, 0, 2525, 8, 6, 20, 0]
  - [26, 8.996310738868614, 0.6799314090924068, 1.2018958848308952, 0, 2600, 6, 6, 20, 0]
  - [27, 8.996310738868614, 0.7193486068571262, 1.139305960449353, 0, 2700, 7, 6, 20, 0]
  - [28, 8.996310738868614, 0.8156346610546408, 1.2682861912702585, 0, 2800, 8, 6, 20, 0]
  - [29, 8.996310738868614, 0.7901203989006231, 1.5685111176411735, 0, 2900, 9, 6, 20, 0]
  - [30, 8.996310738868614, 0.9754012302116454, 1.5072594552288905, 0, 3000, 7, 6, 20, 0]
  - [31, 8.996310738868614, 0.8370776657163507, 1.5746511895340747, 0, 3100, 8, 6, 20, 0]
  - [32, 8.996310738868614, 0.9543552491889108, 1.6656823474283942, 0, 3200, 7, 6, 20, 0]
  - [33, 8.996310738868614, 0.9408091857992348, 1.582500074442452, 0, 3300, 8, 6, 20, 0]
  - [34, 8.996310738868614, 0.9535848661801842, 1.5931159549444807, 0, 3400, 9, 6, 20, 0]
  - [35, 8.996310738868614, 0.8830018729753067, 1.53587608453214, 0, 3582, 8, 6, 20, 0]
  - [36, 8.996310738868614, 1.065022469352904, 1.647049285348242, 0, 3600, 10, 6, 20, 0]
  - [37, 8.996310738868614, 0.9841073927826873, 1.6337105381264827, 0, 3700, 9, 6, 20, 0]
  - [38, 8.996310738868614, 0.9169968331572325, 1.609544230592798, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 0.9847221445498926, 1.842423929748529, 0, 3907, 8, 6, 20, 0]
  - [40, 10, 0.957985213027778, 1.7768471373278834, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 0.8430815976794829, 1.7833288049004912, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.0363491410673522, 2.0869934201981426, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 0.9078018607650093, 1.6247503916689785, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 0.7784494359260221, 1.4033076465093102, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 0.8241841965767006, 1.474905197559035, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 0.7594506637204654, 1.383031943235146, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 0.8352798656836995, 1.4570224038451984, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.0929466762688138, 1.7924647101781375, 0, 4882, 9, 6, 20, 0]
  - [49, 10, 0.9930290458993111, 1.5029905720860244, 0, 4949, 11, 6, 20, 0]
  - [50, 10, 0.9941990424297329, 1.621993571260133, 0, 5046, 9, 6, 20, 0]
  - [51, 10, 1.1855990070125575, 2.1058883878528376, 0, 5153, 9, 6, 20, 0]
  - [52, 10, 1.0834478953828355, 2.061983507891143, 0, 5252, 11, 6, 20, 0]
  - [53, 10, 1.19156573760444, 1.9543431009049221, 0, 5348, 9, 6, 20, 0]
  - [54, 10, 0.8603418740184536, 1.9159446158540394, 0, 5457, 9, 6, 20, 0]
  - [55, 10, 0.9838540474357488, 1.8369351547566581, 0, 5554, 9, 6, 20, 0]
  - [56, 10, 0.9959573315841829, 1.9326629618833249, 0, 5639, 8, 6, 20, 0]
  - [57, 10, 0.8325418685954021, 1.999460737047389, 0, 5746, 6, 6, 20, 0]
  - [58, 10, 0.9674915529347701, 2.0928871965942792, 0, 5852, 6, 6, 20, 0]
  - [59, 10, 0.9699367837208055, 2.0143972685129734, 0, 5959, 8, 6, 20, 0]
  - [60, 10, 1.0431289375408566, 1.92454934957918, 0, 6044, 7, 6, 20, 0]
  - [61, 10, 1.0905836557929378, 2.2060235244661457, 0, 6135, 9, 6, 20, 0]
  - [62, 10, 1.2062560973919607, 2.178501334844992, 0, 6243, 9, 6, 20, 0]
  - [63, 10, 0.9669104287426599, 1.9192760593769587, 0, 6334, 11, 6, 20, 0]
  - [64, 10, 0.9469035505679796, 1.7700245771253535, 0, 6429, 9, 6, 20, 0]
  - [65, 10, 0.9432013552122822, 1.8739511814406122, 0, 6529, 6, 6, 20, 0]
  - [66, 10, 0.8910233438829581, 1.456801022259494, 0, 6634, 8, 6, 20, 0]
  - [67, 10, 1.1361311125976556, 1.9667365875437732, 0, 6726, 7, 6, 20, 0]
  - [68, 10, 0.8794089793786816, 1.6439502489558009, 0, 6827, 8, 6, 20, 0]
  - [69, 10, 0.8915526565731472, 1.465417520160748, 0, 6916, 5, 6, 20, 0]
  - [70, 10, 0.9667271617142, 1.9654389919795228, 0, 7000, 5, 6, 20, 0]
  - [71, 10, 1.9268234336663976, 3.1619582746692907, 0, 7100, 6, 6, 20.01, 0.01]
  - [72, 10, 1.2838027527091667, 2.7081483060178018, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.8226000549507777, 3.0153980302138583, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.5999539382411572, 2.779784724647681, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.552449255431637, 2.7181153405200726, 0, 7500, 6, 6, 20.01, 0.01]
  - [76, 10, 0.9604016722043973, 2.153461538930429, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 1.06261012752786, 2.220815563874093, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 0.972203557991126, 1.9269872413911902, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.8738327615420316, 1.5968377566511678, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.3486940995145988, 2.283860606144161, 0, 8000, 13, 6, 20, 0]
  - [81, 10, 1.2253901307143307, 1.9832492787684675, 0, 8115, 12, 6, 20, 0]
  - [82, 10, 1.5137928299022994, 2.6985672215254475, 0, 8222, 10, 6, 20, 0]
  - [83, 10, 1.188560914693614, 2.5562067617074837, 0, 8318, 7, 6, 20, 0]
  - [84, 10, 1.283911188361966, 2.505495881747411, 0, 8427, 11, 6, 20, 0]
  - [85, 10, 1.2328474923127055, 2.3743529771793805, 0, 8522, 8, 6, 20, 0]
  - [86, 10, 1.6580962651061002, 2.951269707922038, 0, 8623, 8, 6, 20, 0]
  - [87, 10, 1.3262577421033035, 2.5613514195617615, 0, 8724, 7, 6, 20, 0]
  - [88, 10, 1.4357844997623408, 2.6783018464485373, 0, 8815, 9, 6, 20, 0]
  - [89, 10, 1.474436190406674, 2.712184266241483, 0, 8923, 8, 6, 20, 0]
  - [90, 10, 1.9522430964464805, 3.1792782827200354, 0, 9006, 5, 6, 20, 0]
  - [91, 10, 1.1264388400884175, 2.40061020315044, 0, 9115, 9, 6, 20, 0]
  - [92, 10, 1.1307084855801977, 2.3514606421517037, 0, 9206, 11, 6, 20, 0]
  - [93, 10, 2.582045137179333, 3.4377209796669854, 0, 9306, 10, 6, 20, 0]
  - [94, 10, 1.8778564469265517, 3.0069892175352817, 0, 9424, 7, 6, 20, 0]
  - [95, 10, 1.4072743295744616, 2.666224369739266, 0, 9507, 8, 6, 20, 0]
  - [96, 10, 2.0191405263830715, 3.2827976895744855, 0, 9608, 6, 6, 20, 0]
  - [97, 10, 1.7392948039177833, 2.997939252716992, 0, 9719, 7, 6, 20, 0]
  - [98, 10, 1.4286642455204697, 2.663658559000701, 0, 9810, 10, 6, 20, 0]
  - [99, 10, 1.2965746972520023, 2.488313812343154, 0, 9909, 12, 6, 20, 0]
# checksum 3ee45d3e1ddd1e87
