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

rng: 16526007355953054726 5288576527193429053 13460811957296140004 2672320808169326416 9805843539286494883 2891831021931014312 7727607499077048157 4541551553553173205 12492438327162177139 14315191067072276281 13417027798358650437 319273478855596733 8730961311877668660 8734266895102466849 3738685791553584169 17869994486545443534 5632179268740595700 17126288000060899292 8668554504107459163 13561949919955597523 5924364625055758213 17668635338126264690 14745807932305587839 6037679336216732227 7827520859810342843 6455567895721361176 373491256715254227 7645633015925261593 3223785213426210892 4392453219860849446 14736043236287791022 6484316663690243951 2823309207494444102 2860849065757447569 3290786075885533514 16382460721896409963 16882817057285982779 16194712084949795933 8521272269851988963 9748736728354037324 16236932784660690199 7518053860917967069 10515995037716759918 4949308181763256650 7389219422097207155 11936245145312679190 8004017641963835549 3606068902201190774 15683460657119044973 764137296546543374 10192803917438369486 2180282558181542267 3278789806879980117 461079705411593318 13859552691178176144 17424695974593777368 7255578029961540703 9504350281579434876 7491627964918277899 7242218125137849973 2284644768899322095 17939068210071004192 16126910642612835510 15792364710155001818 2490320171329062758 15841143804827864883 4105813957814525266 9465856982620972455 6461879572381221430 12252277110137914412 13322793833348039109 1947595192975952324 9997020231874275525 11702081485820188798 616939147425384812 18337868384902373057 11072390622819951258 13538929771815797569 14061257371108347385 5340894348171173229 1636196438471144743 10719611649860941025 10397774995232863079 9665052291178073657 6359229420921050893 14402439264949418148 2760181409936788999 4960461733893527793 11347606106204247560 9093096470633391974 12980123406705280520 6285800687898523784 2054853863273973794 5738757320976909810 13697462153839961909 5534706819989748147 226563444149932199 9590574980848185527 8852616514019066513 17839977712797744216 10791758439110485207 5678952000392255805 5486339679631069029 6268037752480115702 15775131131954892886 2229089712521901129 12455627650717987794 1270352843349064177 8490252905285661887 5141582900887017134 8925813933981789122 176267493696589577 1875548157073847743 7334848235549112263 12202416426458969972 12966512185426707341 2943461792747198560 2247873182129230606 13546385433155571374 2124077521843991455 11973625849894842897 3634733246735763022 10393101380178263471 7244843321074336739 3368292821343650855 4584540134555444280 7277425870712261575 5880559406012559465 5264296150708533604 16628959703072334276 9383169091722382907 3088369405770993534 1797755958098718341 16347985365521080537 6443081775504114393 16550184422069648711 9555899412812028366 6940694089399620183 13912477252835158637 10020170332763000798 14041454261310820997 17213096049680819160 808548299279108521 17093851877625861900 14891780305114256524 5461908838127679985 11899249274449347897 3264482877734211047 4224472409251372190 14397769134257493124 2008325200860142196 8596667162436675526 16464862064624636007 9147226038518581765 13139405713014874313 12572565526850476897 17298243053698148768 6364116569577197932 2516414981988663544 10469368920868227948 13675794476888106142 4508190557803032841 11387348643342649117 4000247394836124242 7940720390177407129 3789743468249179216 12447214593019378663 665737236309032361 4576941810334893128 6762369219873506871 10600748767302282325 7950611143115434054 5860425971278003712 18347373796518113953 556349078162302137 3641727412368479606 1927747442906623442 3674790339671822341 6629289052183547738 5120281236915612754 5728040177606612891 16769281963142848116 3968217409064873924 16743557808058350351 10416411933748362177 6280027591524790657 13756719616430037942 6454815108723810474 590804875102141538 18055891530332859484 121362348816038976 5858632840262828134 14600796488241252398 10466532411940006208 7963841330619285850 3963324967836573394 9436542098337320422 6359229477359293648 4831379049505680868 4364322842189690761 5035402825406459406 4936075466728176095 15989939561181968852 15936229029060261718 216247093493412667 3434186602643523367 11819176170144817652 2717352073696974465 4406110086920352859 13485955104511379334 12865001155141737279 5613966127980890698 12206472625017231732 1390749738900050478 7400540813917267175 15671158297401135114 16939931126046574934 4737064991786168663 9620944318422072140 1784704988138512154 5614088139423966151 5801904594602542877 17547156530267205387 4317483646702002003 4601954959400666272 6514479193296779872 12498707571664206927 7748298812997419707 10303600295378063660 9912603940630521298 8965841308211803172 7001059242777199369 782228479949199608 6972377117989436479 2909281314044877449 9565999471252253007 7125021423239609178 15515377732210530228 117389739547800739 4003672811791762882 6584806492588877202 18186760176016573029 8918037981711904756 15806825408090103475 16468294419116314348 7152098692244407847 730513989392568231 3546310740218617229 8543372936504592846 13021461161982349879 12437703882950303085 1665173305509964050 10557035043191092956 520569623275296000 5023381775167344199 8823424413270863055 7280338989485686342 5746261454454949514 7105049999039376625 15342839011744302633 14584366090486124031 6273632918475552005 5152397106395023579 6817123418721913942 11221012365371319863 3233527156992166661 7791420715274237947 4162552151941621834 2410953697740326723 11291860803622465083 12510638935931272362 12630400595288707013 12333369336662025780 14411300693456030350 16412981081889122405 4329179070024222890 12244157487482726056 18113612254676429319 15553581004718063777 2485410266224524317 14158955907873269320 16457570305819785812 14533853728486304994 16301745545141115738 13168680744825125059 292857892893057956 10727196367245320644 16871299280814677272 11201916425085861295 4460514292421798996 3645179276413221548 3736270190163765820 3842072272036153357 2559178551910385281 7400337818845371091 13022180567207014611 8723529934148887165 10364548436452470180 9647055938460741711 15146873526408763800 9487578709270170284 13354051083099319170 17524189509524647446 18168669135627954454 3427851602825502799 10735989090560708858 15313249537263214378 575704918029885677 13433715940157873921 12806454213729515464 3334399102787063233 13853800436331911522 206
next_genome_id: 10100
next_species_id: 151
threshold: 6
innovations:
  next_node: 16
  next_innovation: 34
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 12, 26], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 13, 28], [9, 5, 21], [10, 8, 23], [11, 8, 25], [12, 7, 27], [13, 7, 29], [14, 7, 31], [15, 6, 33]]
  splits: [[0, 7, 14], [1, 8, 11], [2, 5, 9], [2, 6, 15], [2, 7, 12], [4, 7, 13], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2655311695119837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1988761659691329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6871073850619548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31349736026614156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7286093996704394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7772432720641563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.748682668275396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3492430170819487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8880187089085978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7860753922561905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4110755801119628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.516081993214941, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19733131374884313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24778049311598788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45402797403815875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9661297979226764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17159627261344917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4551353278499113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.366580143940764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4581009858179328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2771546108634477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5412203834471063, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4739246742586895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7953064925157434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8299953439778331, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04842241636097122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6831432764617384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5515113118392707, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0280820327803146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45916302754344374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6871073850619548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3917882190654847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3689237173707973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07261966472126691, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21550566516852798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.014290402047996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8358506394313472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2501503390795777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24850358703889816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.6251478656516833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24222635344307053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45869246377451756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2207833950601445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.35916785477070795, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9636286927377382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8658288290984484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.030246374305818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.782775322829161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13350786484908994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3816397664739872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.228768226102962, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.39044170033406733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.921390292968729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6619509441827718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.52879668456722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24923372939441035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9445948573357941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9345936757282094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37121444237025436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.430559114130719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2653740646612037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4739943566259308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1766218426592365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7764476675838705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45819701821680026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.92921763067588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03964727623619392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7303127399406337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5404567389236699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.493383327492504, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9097121001586297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8059132186305781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.97160065943216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1356724661730546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3686405708961392, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.5133100069260963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02041014659807472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7303127399406337, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.493383327492504, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1624063175331651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4177280909027157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6449960978421102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.430559114130719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.956199297635922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1882138450148435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5037201065507215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6234948935738693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3516845860210815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8590910315841944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.984664714963543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.979095373484503, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5373349929578118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19843865694345475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7504912913253783, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9398291381583421, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7517992618810507, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24923372939441035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9345936757282094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.430559114130719, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8427634457801454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4807954134374495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5481782862546842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3516845860210815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4259567426104147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.493383327492504, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8626623584586568, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1414670458869693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0911663305858277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.1629732748048847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9951410722949598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5077488318112198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4845129346555606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2807010144201763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5342757476233819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.48588499998004697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5573827957409926, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.336026278051007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.004024959615535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7829485882691019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07724115165093706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1826020682253036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6137459612179781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.297172664721629, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4371393114020433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7413563707377675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8362893643228337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6295473338294879, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7008813434873249, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.064987832293901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6258076230249296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9363024355046226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2228814356741188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29618453372131265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3847368792892287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4703117506175896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6856558437387952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35426613096678117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22290210686870804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3191027659612113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.721907550376976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34664754749019094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.730034109114592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11239146296659266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9667260996969813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0104757531581396, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0036715226605262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.064987832293901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9172383670613226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3745019389837143, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21866741669023998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.7308973903941194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0963448184508664, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1402787513225614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.576894174085389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3456523918402895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28651573151423065, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8846290014092977, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1826020682253036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2724304897905685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41139468047376393, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8334846781004434, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6500939161591974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1826020682253036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26908298951827647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6508166215314206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.064987832293901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5430995609752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9525176988253172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21765614923524712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1826020682253036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3091306967330578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7497753785296086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03368346841392178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8884190504225276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3418442397698338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5191386718060906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.973394910147489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13468182332962003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5478248854783659, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8397399809964664, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.513454610655768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1575984013190326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9003264355260807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11169037002776899, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0248884981516582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21347121072274633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29285327638700076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.968466474139088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8954993144963114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6995860756763799, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2622425162967783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9911371675922642, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8084916294385418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3360481745711391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5120643868770215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7831612053871368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3398908640808215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8837970699361233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1314976134419945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.452900031292237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07467339976539822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5550979432093062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7677788578617871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6767044552483623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2741799565823952, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9738724217840481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5610818683731711, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6963066290758979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.388004504409133, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.419382073313577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8459340964125488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01845224980393778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3546564848315059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3174742321190254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5761357562863145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5618324922788283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0937237217819315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6137310626670516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2075519313569554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9655294285137189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5743294576898279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8572803829448494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6834485689053853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6928371727956413, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.37954520749264664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6508393709093353, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2441909671556257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.536839755587004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0415265314252657, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5965473839464601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6357454230259856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.281039965617988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2333599615954816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5287489669377489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4862393449202875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1181998706607748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3612536853094013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6970584749259126, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0711203309057995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3747933248026112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12369739232719817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1637239996226996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1648261028135884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5027641484454365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5807003724087242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8883355048408669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2062730214579762, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.043608951153625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0063304077250654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3871946564582285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0155822864473019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.011658315772161032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4596589091152468, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1902484279201757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.305037256071092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6515540254104204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9401834734572921, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.458626955877629, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3680443426135245, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2849975374364446, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5139205556643183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2582173745279879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.328347631790111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3612664963972146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.466686499756512, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37613888444059923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09391878465951409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7613524963783289, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0175335717196477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12182369509466734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9412990769453976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5866916629982013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42554448767971764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13986156423491058, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6272523111117174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5631783223897808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38541304322909414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7280560980173667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7863432204931381, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7550982993818753, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8232939572271565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0377851830893157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1363271710752316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22563008908689008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4400425885820114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0891855149395504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5767549935414593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48462833262018845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.305109810869019, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4906521363045695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.048696262852090555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2175705554189975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.143638174203308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2688463217300554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.249350857698442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42967665204308025, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0900415833078771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3095722055810009, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.607771256950701, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5593870177550169, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15638437773342462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8579461271505797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5054258390930246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.829857915435539, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.182298539486252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28593920400350303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5637558616383056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8050427865169096, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5126093992520083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7424723668942148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28006445203185054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47172878366754956, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9887349374543422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3934753538913846, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.470934645697128, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.416446981889188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7772821003049399, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3567338922224569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1614862432268952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36992631558758565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5415101817260202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7999845789635186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9476403543760998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9295162944315388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7006757803300505, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5938789968548792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.20821832788972, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6864486608480188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.38783774785294023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6839498363169926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4709243705312822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6621159125068232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7115191115263972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4958267035256301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3456430576613825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09816901942478462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6637921466686696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8546139835120612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35252926750945524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9674877987570334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2933329422662899, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7543860021302677, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.10978481783276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6327408241095022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0516068985490192, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3810308354982713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8318530142220926, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4445142194568899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9086315036125912, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7772397622091622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9840170351262666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.634511414261099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8785959827340706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06932155997112877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03691823872443667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38603101295089254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.382718996760325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8004079751737343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15056283134508508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12498488210388203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2768628826631284, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7914952741961221, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7069309141242464, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2748543046781164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7514913906333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4093077071605299, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10485714477075703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4880349252814695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6006357991781914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.126000164976512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7854461579237988, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6099671836610687, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0967663373798213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.082254833562176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.510887197668784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1618067559881962, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29950445013931504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.060467432847067015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26414877116545754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7784961438771086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.274888999858347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.394387929359943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6901453390640906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4071686053155257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5824858245206758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.102222248273734, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2313375270354453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6829162586933895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9294602578648856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.519311329916777, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0525373727977125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3744492261737875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0408205297813276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3787550001731894, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7514755354387791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30494327057187876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6970562041789803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.387736585388885, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.039167725470927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7879182859444984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7590414087023496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.059052802900953105, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3001510679233547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23849233369053657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46567800009712035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0320687297267304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5152827421570692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7866268678166817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5642269316518969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9248940558706897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09536356070443455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7164213867949423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19267950321297977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3131530485573706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7419701930741707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3737404450915425, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39528355614411426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.48566428086961827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.281269191440341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1272134415460062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07417868628872659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1327992360675037, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7744188334161093, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8971402176056908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.061131695554675236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.163972708163409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9843603266484472, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8211858546562323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24219427334380805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5474519148296189, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24551049689864946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.39890130613712865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7403720310687988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0466562095400969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5349832913985084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0129829871865192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18977392984587066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5092153612956256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.943357747120304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.898130173686058, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7770410558835763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9263285469352691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.69124629036287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.301236203176777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22323395858108272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.161975330136896, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9660127584956291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0086847088892252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0170462970710948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5369555784645055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17413573442662467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5601192223336712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0589899879386757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8431269633165517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.301236203176777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2947530015888364, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5433182859656636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.060166730475765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5576540881242256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0086847088892252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6624421755825292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.526486898649921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5369555784645055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39247408887579005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4486844941448638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.456038262053643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.341752535188663, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7770410558835763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.47139064914511464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2368513968659882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2032992337697589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8470030424604051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14859379869672584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6231682482591274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5433182859656636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.063779096236226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1028849023817144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0086847088892252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0170462970710948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7323805940213577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5369555784645055, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0001792045619309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17413573442662467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7060383146910282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5601192223336712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.6571808111512643, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5491966224263272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7142959292619253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0309891540128608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4205539297570646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.827993236519923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5251056669057516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08290725162055684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.952901999736423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8020073295055259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.010455466089936472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6622610795358403, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.387424387438174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2761998616931374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3839541529921455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0777496673016915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.694787547046887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6902653215892267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5474405067054406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0908064218813873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20456638651455708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23850477729803843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.912419262614627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061255445085746985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0842133450332323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5117527199808285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.026723050797359, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8418975288051422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7359490749882258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3839541529921455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.694787547046887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8693970279585066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.130585945098785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7933039070172446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17490707857250642, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.013913823542332, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.912419262614627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.234496951486968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7007598257565804, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.555169454144637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10078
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
      - {innovation: 0, source: 0, target: 5, weight: -1.1011705115253472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7918605087983251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7359490749882258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3839541529921455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.694787547046887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.352113898528531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.275015984737574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7933039070172446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7288654614847858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08411312249337993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.349231646515522, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1860270380067566, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9492484311132396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440927126095702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21375931553152155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4428842694765679, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2340113320084634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18114810186711375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8485791249751876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5086711766691586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5024453659510829, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.298060382293446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4664095318616788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9524041946110842, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2340113320084634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1808851648940446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18114810186711375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6318931185104711, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8485791249751876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5086711766691586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9947060987311876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7976907980154191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4664095318616788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9524041946110842, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2340113320084634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9103327479285563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1335762417751611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18114810186711375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8485791249751876, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5086711766691586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.297493166061654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03339779129625697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38401623812802854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9524041946110842, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5267074802741938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15860595499550928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5607183121159888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5242376133601151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5546453866820706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9848372012283528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0006281063266311, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7017058788086317, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3712984503462151, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33698521834709183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2648733481100924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0519191620537689, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9765746793983987, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.581633743421642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40150696323698787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5086711766691586, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2310663385490896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1548941375513961, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3712984503462151, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5262070753936827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.005324068338631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0396202218895687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4735092983801308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5262070753936827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8415755553693265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4903181488082266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7664568899913056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0396202218895687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.27086225753485754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.044815705038132, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4735092983801308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.057861286928743594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19035022882938313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8867670771256512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7965683957209796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8835128575393337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493811378762452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8909187591350805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6546560343377611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6316538023306485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1627679032998055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.298864483955874, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.043428341083560806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19716793140971045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42175901240250946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5459261185986568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1709709029089543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1668449946668091, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6421192115200982, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6624984758518155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.046378938299018985, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.057861286928743594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2834733507604728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.697312472975254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8818711010326838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2752301042491335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8909187591350805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9693583086582005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.057861286928743594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5457106764401919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8075556277626702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6660903674764242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2752301042491335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9699114570992546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2493811378762452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.542314448421884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8909187591350805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47915992080562697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3061353110411167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5979095220803398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5266979439578253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9106675840188507, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1246767234239409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9562937188329123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8236900085210864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08704913147284293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2098366256614257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5691531802530994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10916119171177865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09434728787286906, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4610771807747199, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18341687085847247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3160602894926081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1277535494065276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5625035606062867, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8969676173793731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1225725843880558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04853393441566611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4393186639531965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3975415304760008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.003832812806983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882845835564047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0744871703522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6197426261580854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7306731941882518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3630982484275418, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8325992133603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920126410069654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9886170525998645, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32927025196267934, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8969676173793731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0173165820536803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0088151604208275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06075006495478766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09346570485287309, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6267563736527499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882845835564047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0744871703522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6197426261580854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7899455332103874, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11016361491683391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8325992133603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920126410069654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.303895116041132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9594315174754955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1173177133147465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.4065305685000675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1225725843880558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4559575990776109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6124055627254249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.003832812806983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8882845835564047, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0744871703522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6197426261580854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6767549384509208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11016361491683391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8325992133603162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920126410069654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.303895116041132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5887274870638182, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8969676173793731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6164942274847065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41241406522283697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04853393441566611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3377451035881605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.003832812806983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48633258286196834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.557443783719924, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0744871703522496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6197426261580854, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6767549384509208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07478758927938717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7154562351995004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5920126410069654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.303895116041132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5962811931941345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2811692127116217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43498391924373625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0734004276100437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6253791800448014, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14900730702657883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0734004276100437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3913522589279499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14900730702657883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9779106814017384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4891790280197261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5400329786700073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5474181081369985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5885952614711472, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14900730702657883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7194891973440907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.286690957485437, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1656530370765719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5525214622037429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10490965310487205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.37766806484045046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0734004276100437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36102920280827006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18123419651791894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0424197460725069, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8970283687179146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12275717126297325, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736881532138238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.6237399155746868, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3508466625799052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6234369528231517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05789218427579468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.515294182975597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1156218754738199, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.311911196702917, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09790020747440736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.726098255389991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8587830009571176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125665448345709, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.617352369998158, enabled: true}
species:
  - id: 94
    best_fitness: 10
    last_improved: 87
    created: 68
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008]
    representative:
      id: 9900
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6979209226886085, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.366119068261906, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.046355659563498436, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8477415629731596, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3467678437136551, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4721805892783477, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5426671847729383, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1086926730145028, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9874393076765939, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.805716132385902, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11829686441415954, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.0205370452143256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.22850688136476371, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6461695318445183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.1252190147516143, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7208423337115675, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8363386393799859, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42304868892966874, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8035312214452346, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3171426177708662, enabled: true}
  - id: 99
    best_fitness: 9.309577029812427
    last_improved: 90
    created: 74
    members: [10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9489975228144191, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0727376477475778, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0835865473906583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1617146368391518, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.14155993610678785, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4391888742411454, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9086763917749501, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.32287720438411216, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2352154639263677, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6254379888730353, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.9993892575082315, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.042805501461341, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3171511412425183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.778379879826793, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.802272172945995, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.095382359455415, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3990122855960442, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11984550187939158, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0891325251290631, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7566120691616742, enabled: true}
  - id: 110
    best_fitness: 9.526946440318403
    last_improved: 98
    created: 78
    members: [10017, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5694164222410816, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6104824322536246, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0104049212638744, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2197424306104607, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.05686179782030765, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.061930395032513, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.1798810495526202, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2606253698054262, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.047217553460287665, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.14435132279913723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.14847483266846867, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9164600404911208, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5758573471180783, enabled: true}
  - id: 111
    best_fitness: 10
    last_improved: 85
    created: 78
    members: [10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10039, 10040, 10041]
    representative:
      id: 9928
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0230737970184798, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5993907421909828, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7315283569077262, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.09737938548658301, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8228143661742671, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7878400761353033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9142508639787646, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0187404535880735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9909852223346851, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1143936729596515, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.2460708543175214, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.668186243901008, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.388156603042148, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5284785590879113, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.05005886418005723, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9633424657785558, enabled: true}
  - id: 114
    best_fitness: 10
    last_improved: 83
    created: 82
    members: [10084, 10085, 10086, 10087, 10088, 10089, 10090]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.393036727695128, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3625403700007062, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8311506846419956, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5431443541400829, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.01248684304592318, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.385294012869393, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8943586494054987, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1756473265189188, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.7596533048414276, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3220259146199669, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.45109110636546734, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.146007744293028, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.06473510330292487, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15457398321199428, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8103085851014283, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8365549700424968, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36601693079346753, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5772116530812091, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8937391916674242, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2578334840170817, enabled: true}
  - id: 131
    best_fitness: 10
    last_improved: 99
    created: 93
    members: [10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7345813150510931, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6004043434802302, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9916935604272734, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6808234303001717, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.771751487769018, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.23648402138025088, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4119901867552023, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23962159252827941, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.47874696358066515, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.476961957618497, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.40282284459001383, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9312231667955603, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7012137070709908, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1670935378503513, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.33512595763015024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.26511841692668353, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.38982607581237616, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5290405312110189, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.794009587334133, enabled: true}
  - id: 133
    best_fitness: 9.309577029812427
    last_improved: 95
    created: 94
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10075, 10076, 10077, 10078]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.768792359854068, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7758310137134823, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7551415798049737, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9382346081762741, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.32824319142613323, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.39045060262747, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9209857772083301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.7200688834003928, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.0788564883820646, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9131781046390692, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.2144881144225392, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9925146471015063, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3505709891540907, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9630469980718859, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8781272298624917, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4593878286150836, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5646212945392179, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1005459539630653, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5669242103661977, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.4362198150824605, enabled: true}
  - id: 139
    best_fitness: 4.779515336170058
    last_improved: 98
    created: 97
    members: [10072, 10073, 10074]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8432479903865332, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.943196554418545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.059830061754858, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7256114013334363, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7772817932555653, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.235404459984639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.1086686690377143, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6177602465124363, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.33392509141636045, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.211063483664906, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9253849947311037, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2911599817282355, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.061158077006879086, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.810715964331539, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9792449657376068, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3429820254433387, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23649357254788617, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.41532980369815364, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0218965664253576, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.27993713079366, enabled: true}
  - id: 144
    best_fitness: 5.902474650532797
    last_improved: 98
    created: 98
    members: [10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5659308914519865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7631844862326673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.273952031272768, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.07234407028670575, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5294778913292425, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5610946270535464, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0073030665012144, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7396541039769311, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8125894940395713, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.0446488235919629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7216934189620964, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6460443751271656, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.31740050601444814, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.05495199642227863, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.276513816969946, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7681778714268978, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3989709960053571, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.41254910520139276, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.75608023098889, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.528569910586816, enabled: true}
  - id: 146
    best_fitness: 2.6159228894245588
    last_improved: 99
    created: 98
    members: [10091, 10092, 10093, 10094]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0249806922698177, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7225452097529286, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.46622318230564364, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.795344941362919, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5668850951405209, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1507934349994906, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9243554418386993, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.464984913419427, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0005996966883146, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4696820255217222, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0437250195303098, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6030678114540227, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8335994799137678, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5827000951591859, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2049569643771303, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.276111658976701, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9307556735296756, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5323529059188056, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.4723398761353832, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8828798135358704, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10018]
    representative:
      id: 9924
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5337983856156956, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9817552026080191, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.70786194611397, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18381833410825354, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6582571359315815, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5489917797996338, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.834684734690462, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4516087164614487, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4327012774926291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.16160497836780396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.40969182101229795, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.985875171714798, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4680427061136673, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42284786414071285, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.112781804971119, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.14900072075181267, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.3575642456843515, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.258603497120303, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9656745027033568, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9715243201074738, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10038]
    representative:
      id: 10038
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1335279389201418, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7759640184661705, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.21246224423836182, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.14970206380321843, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.061069887018895, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6524034720088112, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2333599615954816, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.146387393440699, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5287489669377489, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.24970169035125261, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5551430744421899, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4862393449202875, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.326513524956388, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1181998706607748, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3612536853094013, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38607621433709705, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2276758235058065, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2515710100852808, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.44981745143290414, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6970584749259126, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.17143361236088395, 1.1339793832812362, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.15941300876161926, 1.0257908249990082, 0, 100, 5, 6, 20, 0]
  - [2, 10, 0.16456274382605998, 1.0351777042025192, 0, 200, 6, 6, 20, 0]
  - [3, 10, 0.385222817284292, 1.3701325335797854, 0, 300, 6, 6, 20, 0]
  - [4, 10, 0.6592084502761371, 1.7340258877573091, 0, 400, 7, 6, 20, 0]
  - [5, 10, 1.0646857916504238, 2.1129890156043714, 0, 500, 7, 6, 20, 0]
  - [6, 10, 1.10352795144941, 2.4102202339047927, 0, 600, 9, 6, 20, 0]
  - [7, 10, 1.4587871472186402, 2.6235114981503087, 0, 700, 6, 6, 20, 0]
  - [8, 10, 2.086797013763661, 3.053793938407067, 0, 800, 6, 6, 20, 0]
  - [9, 10, 2.1677695019951893, 2.8525801565810154, 0, 900, 6, 6, 20, 0]
  - [10, 10, 1.7751518832801327, 2.5742735252992657, 0, 1000, 7, 6, 20, 0]
  - [11, 10, 2.0910822904285418, 3.1004077914277013, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 2.168787527653643, 3.0631425980735565, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.1729599037956735, 2.6960162206373237, 0, 1300, 9, 6, 20.01, 0.01]
  - [14, 10, 2.436872682223402, 2.9565781437373873, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 2.093093214759007, 3.0767008975421835, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 2.5230019168819933, 3.1522828154519504, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 2.1841803901099026, 3.0664537515937345, 0, 1700, 8, 6, 20.01, 0.01]
  - [18, 10, 2.1032299459140567, 3.0738203946235423, 0, 1800, 10, 6, 20, 0]
  - [19, 10, 2.4376882828592183, 3.1937979836152954, 0, 1900, 9, 6, 20, 0]
  - [20, 10, 2.4352881896220704, 3.1453125643879156, 0, 2000, 10, 6, 20, 0]
  - [21, 10, 2.2963066675951236, 3.212161393965553, 0, 2100, 9, 6, 20, 0]
  - [22, 10, 2.298565323792676, 3.1844392723990698, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 2.1465864698601353, 2.951132216839697, 0, 2300, 6, 6, 20.01, 0.01]
  - [24, 10, 2.2357320208237987, 3.0676849409417533, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.6511316002274627, 2.553206991973204, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 2.0132601350914516, 3.015940416349101, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 1.4648429573175112, 2.687480902256405, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 1.064692906700281, 2.1771561251828095, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.5995794712123164, 2.526114844647795, 0, 2900, 8, 6, 20, 0]
  - [30, 10, 1.8608572003061712, 2.7510494646987502, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.9142501182658151, 2.6576679283218367, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 1.6401593953929299, 2.7705532766059986, 0, 3200, 7, 6, 20, 0]
  - [33, 10, 1.9126964255489696, 2.852700992882719, 0, 3300, 9, 6, 20, 0]
  - [34, 10, 1.345634826554185, 2.4367602230157765, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 1.5621079611091948, 2.5433532041343065, 0, 3500, 9, 6, 20, 0]
  - [36, 10, 1.4944237371562397, 2.445352806645295, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.7752613225615155, 2.9826110547447797, 0, 3708, 10, 6, 20, 0]
  - [38, 10, 1.7844507938221088, 3.0357827556996853, 0, 3816, 11, 6, 20, 0]
  - [39, 10, 1.7745026538953246, 2.80376919717938, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.637718733632098, 3.0060153261483196, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.466082483328407, 2.732536191922799, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 2.094479097991271, 3.1280103162588953, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 2.1958618193869808, 3.2023026567564203, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.907341772603638, 2.8691008149649386, 0, 4400, 10, 6, 20.01, 0.01]
  - [45, 10, 1.9358702175652527, 2.9698362266403415, 0, 4500, 9, 6, 20.08, 0.09]
  - [46, 10, 1.7164841307971705, 2.713341944046726, 0, 4600, 9, 6, 20.04, 0.04]
  - [47, 10, 1.5570266009085527, 2.655122055241622, 0, 4700, 7, 6, 20.09, 0.11]
  - [48, 10, 1.6516162911561105, 2.7237272744602494, 0, 4800, 8, 6, 19.96, 0.04]
  - [49, 10, 1.8908139273652345, 2.50241023013826, 0, 4900, 7, 6, 19.96, 0.02]
  - [50, 10, 1.6335405761665547, 2.5544656037104216, 0, 5000, 6, 6, 19.96, 0]
  - [51, 10, 2.0303417996949293, 2.7362616554548027, 0, 5100, 8, 6, 19.94, 0]
  - [52, 10, 1.9855237629711158, 2.6713073928338, 0, 5200, 7, 6, 19.94, 0]
  - [53, 10, 1.762594260883805, 2.6136903133813387, 0, 5300, 9, 6, 19.94, 0]
  - [54, 10, 1.927171343361899, 2.746885037306639, 0, 5400, 10, 6, 19.94, 0]
  - [55, 10, 2.220022301101218, 2.7123739580604025, 0, 5500, 9, 6, 19.96, 0]
  - [56, 10, 2.110967046485984, 2.8632373562394493, 0, 5600, 9, 6, 20, 0]
  - [57, 10, 2.1282564478298935, 2.715432114069024, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 2.267983061089959, 2.9187480696292893, 0, 5818, 10, 6, 20, 0]
  - [59, 10, 2.304725180112527, 2.798661680521929, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.0440616298290966, 2.8270361491354152, 0, 6000, 8, 6, 20, 0]
  - [61, 10, 2.060716026351434, 2.662158280576328, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 2.016248808862932, 2.7742038666477216, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 2.0365906325152383, 2.6247335395171887, 0, 6300, 8, 6, 20, 0]
  - [64, 10, 1.9646451593906387, 2.9200549682254042, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 2.0116471003449146, 2.800085897055771, 0, 6500, 8, 6, 20.01, 0.01]
  - [66, 10, 2.2545390058899555, 3.0471208120463444, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.2545904776689687, 3.1728834704929074, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 2.0460495536301644, 2.9877604754166005, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.3501764358449555, 2.805506351197124, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 2.4450176254887173, 2.9651265217715235, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.732210669763613, 2.773714365281587, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.8719248466713652, 2.933968366535991, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.8441798320523761, 2.8003109817039307, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.6451326195991813, 2.7204947895864113, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.4396603196167037, 2.464733693654916, 0, 7500, 12, 6, 20, 0]
  - [76, 10, 2.2452385247006545, 2.830059126631591, 0, 7600, 12, 6, 20, 0]
  - [77, 10, 1.8852010645225403, 2.7368556078157735, 0, 7700, 10, 6, 20, 0]
  - [78, 10, 1.945519047457598, 2.8240499924209788, 0, 7800, 10, 6, 20, 0]
  - [79, 10, 1.9474294508813244, 2.6252801953792417, 0, 7900, 10, 6, 20, 0]
  - [80, 10, 1.8706482723032443, 2.905079110276119, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 1.5515070146767838, 2.575627664610294, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.9449222524334238, 2.503359543784506, 0, 8200, 8, 6, 20, 0]
  - [83, 10, 2.0125040643159324, 2.6851031520150253, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.5682106339574973, 3.2357096145579125, 0, 8400, 9, 6, 20.01, 0.01]
  - [85, 10, 1.9278193167348348, 2.7960861614337262, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.4159557252629913, 3.0623164563062844, 0, 8611, 9, 6, 20, 0]
  - [87, 10, 2.277123510456812, 3.162941948075454, 0, 8700, 9, 6, 20, 0]
  - [88, 10, 2.216686398356247, 3.1957150693479965, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.991915488274108, 2.9158028831397282, 0, 8927, 11, 6, 20, 0]
  - [90, 10, 2.2071021455064495, 2.9533161255713716, 0, 9012, 9, 6, 20, 0]
  - [91, 10, 1.9806352086584749, 3.0394631382177697, 0, 9117, 8, 6, 20, 0]
  - [92, 10, 1.832111224775469, 2.651576008731215, 0, 9207, 8, 6, 20, 0]
  - [93, 10, 1.502320064929213, 2.704685210388766, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 1.8218078269274176, 3.037059187308218, 0, 9400, 10, 6, 20, 0]
  - [95, 10, 2.242266087910671, 3.083314278586893, 0, 9500, 10, 6, 20.01, 0.01]
  - [96, 10, 1.966577102967799, 2.8302324280161417, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 1.71502381909685, 2.745133970956239, 0, 9700, 13, 6, 20, 0]
  - [98, 10, 1.8796968351152024, 2.9092643781301835, 0, 9800, 15, 6, 20, 0]
  - [99, 10, 2.1208130072556886, 2.930617440647136, 0, 9900, 14, 6, 20, 0]
# checksum fnv1a64 b2f06e943b043c7a
