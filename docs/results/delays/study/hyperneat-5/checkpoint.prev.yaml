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

rng: 9027187677510491904 14558324161864114295 14585862863718581427 8901123419570623582 17138376415974352053 8549759189786455191 938804945959382987 15117169547934519420 10908823792666865500 15067458739704655470 5936660334901745494 1482757025121285190 7762985800668692895 2709394405236602773 15372996105801897932 11699008996615536354 2673519675582861411 8362665216047072452 2935509400490703749 3554191974882519115 5790772031280928216 4877079641206103540 9057271795809890595 9401131948353520462 14434806127678312589 8972291429257056674 10673095842124942862 5538484235885749674 15149704375684755545 2072715247720710909 8896991614614170670 4129584697881823185 417741168609231497 647108932808782629 17975584387456500390 14289535239809215 10098240238663174881 2368433540001234967 8698441289610562244 4376080764023246405 5215185148111951571 4995159536451715747 4760872533056002456 1574286946920204679 16076012412130158149 16698435963739746759 4594014420250234037 4842643469444637609 3317075195880651371 9221698936024986239 5037525713259872948 8543103862932571506 6958931419930888993 1536044661418835172 6963939617021988522 14232099765990565107 1564186546114950513 10495275778768714930 11079876063994867143 10540329592913947353 11166435195934887303 7264416911888041604 6491576587845556522 5368170560190006879 10743026201624024435 7196872961702287633 5963825298899434130 7656076249402117352 13219423025179065389 8432625907424054831 1008745615213616218 16293828423128645432 16746887381513809895 9749676421816300568 15525810999745663710 460264887252980804 10990527441023699020 11374793014312818912 15210908800667012040 5512070023016030209 16553854963217370144 6859543271976382240 11772120696721532999 12565496910658505848 17646601320119592558 15686735480819031603 17647340742966325134 1032851262258345154 1062044567309179060 765792916993845008 8612906638276624342 15662786600058753967 15220769460836317274 11054902838650140384 18017468925136507188 4739018148782375959 11720366064288503654 10130488083179130444 12797158850647372194 299757200678210348 5917253830367376987 11353889385897935184 9681976699552554070 7108474943154834239 15360050511271138244 588159798801635118 245381977385482852 7999752655137973110 4039738186258334383 8551336712359823141 8788152599058692838 7262911158135004359 8358641861557749602 912628074569999487 10605164291821352364 14947619305832832944 17429206728212616793 12216322415945107956 18416981654466663645 9817310857572670226 4234624256275896228 14331393777958921323 6497674298067860183 2443155964544206318 17887160267135275061 1314153777782205664 4323966078108582809 7299592483960669806 10366561385914672659 7157537523296991959 9930004919827467359 8727793051849577389 803566931908984003 14321505081772491158 3442478665896488705 9174670523725331657 13325573622850969055 5969627424911802498 9901600186416605311 12178664414167280414 16533008408195458347 16584449998912714717 7920197850590770513 13140448327804050494 3453582799004713812 2353391192974189320 4018921029784655477 16444820481943820899 749834980571129254 6728967555679136785 3556058288036586004 11417237638689280999 14569325643420620141 7239850394580689749 9698551457882477764 10916426750046719302 2509586137771286307 18347464487897563128 941705493950359822 936122425557990291 13926250311286964811 11489193168444081726 18385532815222753504 14547784050503728219 5440173365543538503 17680826457013542983 1486447447339784015 15682692706930820237 1706790403713958796 12468281798192356325 7745982836556092211 7137374713120206517 14938418198929484886 5221830887412717009 12028780305483396375 6076217547675060190 8349031140919218503 7665765888572817034 10632114145850028048 13762798362969502215 10864544169049649020 18322246286430511294 2014296005024090961 14921563823637812625 8881414900417179554 260393954373327344 13140634175129279768 9115551304589269411 7091610115842617610 13907151235864871767 5190356386300973386 12412999319664927918 16044782461123823954 899056424739544557 9482563478984622031 6528591343670697126 3608944697818965950 8377716539302937358 11547835931477728459 11109460742714690228 849907581151029727 10621848115327185685 8245876979475891961 301266223673796777 13182526152373514417 7093077956017259795 9766825162761514964 11313773868002721588 7024498014059135220 16853282835203439035 3526491856666924482 637084071507624311 16354039110620208901 1994209876869455508 926050493611614237 10655263271597962949 13624051441509301555 5921758393873451368 5780063093818435569 3159361268526803286 18417013495474690230 17826811116438201315 9426321787131045199 2770850368384657105 9518875147750367337 15643256632418922838 9622551656303249882 16815137898634483966 2439224791969997768 7488574639471432033 8951329212908893765 17303081277187432787 9118178111399978937 12555408301703355942 2499303042765161940 4589418484775134296 454142206433148386 12493852028129156104 18307375231524555590 12941005297326614816 9490888383758529098 6262463959785049955 12199593968945834728 9482555422888303541 8063940726620389168 13462204840724761344 2931459609805829286 17808896208246290259 5729914413661237480 11707425970589571978 12534734919293727216 5714175674967993637 4366765405218778243 3285348686299721511 8161725854651484575 8642068318630554231 16325774676538864687 5326137373993129418 3723666606668468372 4389603550682533992 15513006933012015343 14530169573596239502 14318719158199316693 9156655572296222571 12946918585140417296 14679947403484147100 2219063974255293525 17742158129488209931 2130936282207324550 13122862067920545836 15051956268970124295 7092202652299252964 11292358123586574354 13501312849199303598 15005783792740165466 10811288072564802174 7485794858383933586 5201794933871053762 12367372823043789161 11620235721110924142 9999301648822473126 603504357766351763 2015532585026094566 4620741751548303166 6383357080720474632 6149073233575724557 17210399439277918012 15078233339022679796 16991275617970808312 12681366705853732510 3514404086080313401 8988687975443723872 9024353244196430688 7690461161096510574 4249373359317286150 10842356975942733413 1987639440229983349 13901994947392657347 14879501686053811163 3842628128821291703 7452534491958951422 16249138965354910428 17249580153847254384 1247309414040669629 7350898880687722399 7774127417255847320 5757926440486080064 1861016010424978973 14635594983975143273 5219044662803814454 16771245754132424095 14609219499988001478 133
next_genome_id: 10000
next_species_id: 19
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 12, 20], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19], [12, 6, 21]]
  splits: [[0, 6, 10], [2, 5, 9], [2, 6, 11], [3, 6, 7], [4, 5, 8], [4, 6, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24409943286153424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27438688346967033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4034542077043013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11402525987073353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09165604028691998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33376302232187594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5636274451779386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41199813075049296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35795427832051646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2556884976441217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0011690266659465376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7552749964724326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1416494504927939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0997377685718581, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11764000862743906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8531201480534888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8410607848907447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24134593918960343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4482823691378756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.165758156586725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3219276755365874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8783686608100523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040212831983880815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.081809919984555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1694943093485775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8818004748690665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6447821471847637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394867720919363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6890341185280657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.688445444117908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5312276929363047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48206030008750134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5638822915491568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7484417513978856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4999627120539071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2643666962226932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6029967409460526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13123596544268007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117814221979367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5491307785602618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6556982968081576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8644689772553169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.137646391570878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0949799316475666, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510795123017195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8736786414174408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.354852523595946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4217373034225067, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.594889550862531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.162278369268843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20070266989125074, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44411631223295167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32117051229164134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11512044105972226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6430982027394716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.350093641798693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9644700854703407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12095794554876338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5176679233282866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.214060957585697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8499595750861806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.500571901105711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24252690296155954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16456722761954123, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4958762129965346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3562335784102484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5963975725014792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.651608518097266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06941665757901505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11347388643185286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4486525289170933, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0814016653226396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9730205145924213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32806836307087095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0901048062318253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27285743033356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35044102620565654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7240905769452324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28532058382421277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6923147316166708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8697793569387393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8343948681327045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5817038474209244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08871595990000936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7417416093332219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06340966672019399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1840403504587769, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6200349336179358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.021721783326448307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0620176996023545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24847815242367807, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5988146693270924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14832568315133332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.683994596131574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6004352863681108, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5141854820562265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36933304186308547, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4500290831575455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3051958371494194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5477192844463328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3270522230020778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3638732024118632, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0962056985863913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7372986278639839, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11722843527181201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48534881553484777, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.324903201748397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4718069977123243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.178059519863926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4875641825741801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1130913669388901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3106342016606092, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5988146693270924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2804597235920614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8281908894521248, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1448646729871705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369510712000475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5041764681519878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37411493415330377, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8803281639018765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4931346064383639, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4875641825741801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18553167309783752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7240165121508692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3106342016606092, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03702948138070672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6407951205244014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08871595990000936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7736258996274263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649356280356383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.047502352873271814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14769877685688015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36933304186308547, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4165538566650452, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6979561178800147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4807709378484625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0550068107751596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3316793327791476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24416557185898596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7054942575713898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5988146693270924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7227318344697132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7727494497263965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3619008716622259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48534881553484777, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.907681023303219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1895871227168135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.054724578307206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14032851287728132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.108326027080134, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4407017290139481, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6877874322008305, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.009072714318287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7517407748934586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7651302295215843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7698225724275786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0269892776648502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20591718702387407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8941760422130911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.371256702246668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9937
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6555618639395706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3512018381247861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05127014147794867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.049928122927571206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30143700635697745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.534849619327806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6700868714831791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2720729908006857, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7825502448656364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4807709378484625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3229864731729596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8123966350011969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8697793569387393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8343948681327045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1448646729871705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7662436496072845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3840820557199025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8644689772553169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5041764681519878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7837868978592284, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7655852275701397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3604530754657804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3512018381247861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9707092115767222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2860061962243423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9464645307344168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6700868714831791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4621757051172092, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649356280356383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5929684760619105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08871595990000936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2998465635960459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7698225724275786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2726299046443268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9681505819274725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0586691940868915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2315856584735182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35733107153456883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1147874278693037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12655237310155842, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5698870712660962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3160158046110759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03882389718095414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8675969903941604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30143700635697745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5542273314585973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19289039358420115, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.018968061913239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.737654868918967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09665564792286774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0585357654616712, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011532475593577507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6700868714831791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4621757051172092, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13106396633107276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.097551265639346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4718069977123243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.563781218121633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4875641825741801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3765603307678454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7061994485571444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3106342016606092, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649356280356383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08871595990000936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0091414243408081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0822203547988911, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9292680825862595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0147040200431916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7390398181615965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6100215494123323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47953001916869953, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21565478102591562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7112394765321813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7976687742896296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9039694960612962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7298112843112043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8834145405594522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4249843847190029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595156819173847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26767660762903034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5306947705881165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0836852877578038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07494893797091151, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3437963872211163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.079850819705671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26767660762903034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.560554141113288, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1546473413619227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5511438163427773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4615456648108942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6980563189081058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30143700635697745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.930396293559526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1229823101679459, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3604530754657804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5967210724765456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6610444732383197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4621757051172092, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6555618639395706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44220200262027753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3604530754657804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0041096257823894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2860061962243423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13846034110522334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4440183008027727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4621757051172092, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8038329245451443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.194565579933825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08871595990000936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8292768613354304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.34256705951775124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3604530754657804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34489889998742607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2729085390487894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8868880640050414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34992126223167574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.074839016337937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31532094234383923, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4434818401069447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.837886759501004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7760794321807796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5750084775246979, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7322937168015626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4718069977123243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8394867720919363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11722843527181201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9621565813716706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.097551265639346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4718069977123243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.563781218121633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4875641825741801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11517261797586298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3106342016606092, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7747766697740738, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.614748126457698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7825502448656364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1895460956995722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32117051229164134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2616755233295702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.017482982836413, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6555618639395706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0671106123477978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20091873058899307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9219377331598408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011532475593577507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6700868714831791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4621757051172092, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7389378251973137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.488543264443542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587883200391115, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4807709378484625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.988071409961718, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31749243172626906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6798140526593897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.155575504476749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0032503394023142007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5595925970120279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.352035492704869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.079850819705671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6660487764072576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7155553815632092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14032851287728132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5306947705881165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7594377730560012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9656856536748712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20591718702387407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28502969639933634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09685652310462765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8667814624674963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.061840672282653775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9059161789631567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6059307927059588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2294258149401417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.060930629156403904, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6869716643516318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0619307316906927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18774047101158292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30143700635697745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2047705502196198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46441562463684605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36933304186308547, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592826934190344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5225645398075005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0619307316906927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21926830084958682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18774047101158292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3913414022868015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2047705502196198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3342241532703232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29048952173316234, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6524816897828241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2757120138055547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8502518417902474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8717514548004128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2678163438636807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1161885556214406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649356280356383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5584950812441245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7673492411325551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0040938632097047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5020838664446281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.057705915929173734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6555618639395706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8697793569387393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.411669471150687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11041137605747176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24222587222202363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2860061962243423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369510712000475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47648049627762523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7837868978592284, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14460732257947384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4718069977123243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2339013899010754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5357108566284516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31430508601833307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5378358554565785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.009072714318287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.407611262076118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.68683921450831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13815373472714865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.683994596131574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4590565041506271, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49129526233561394, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24409943286153424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6219556006198528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18816044805225524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.89807748495237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6629478482560386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.982299540745063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6705270601422251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0061279532995546, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7802074379163472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6855576114242274, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.097551265639346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6800140091962403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.155150486666666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4875641825741801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11517261797586298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3106342016606092, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0274745134351555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2729085390487894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2816286408780115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.074839016337937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8123966350011969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.759853535047807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3632407874492887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.130329685673841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3840820557199025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8369510712000475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5649356280356383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.357656302480191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32023180172656085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18912872706293382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34489889998742607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8836774768807125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.116648516146111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0559316459556065, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8162674437845072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4915232061796919, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22316896752858806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2681033433726108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2695452945145776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0822045267979186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.054480065989452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5225645398075005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7825502448656364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4807709378484625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7522544645939091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6556982968081576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8644689772553169, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6705270601422251, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7956074002016728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5225645398075005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0269055220595915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19661846119308313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30275210225402555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5023389222304797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2361669601407645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1972762226968405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1375851549378302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4999627120539071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23730005839429544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5313515770441706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7253848103284504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3322038678026746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47670030194031676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954899558443205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8925382711641237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.281617964669963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6244469654992373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.079850819705671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4347849085881303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595156819173847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26767660762903034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5306947705881165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6792705854027303, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3118369771900308, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2390880518146146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8755601808529279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3437780273486667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1628144768930958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8301691817575816, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39346346744030364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2512295293103768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1679779209746599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6398117065704283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5149818791201992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16972860982277194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1585739405357412, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9514325237796775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5471493599298696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7883957041777796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7825502448656364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4807709378484625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005021609449504805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23138006569640496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09426050810717318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03354709192087357, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6386674543397843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6395008775783844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4674076172257498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1401909852729144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8868880640050414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.074839016337937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31532094234383923, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8501844449213662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.25615984498915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8289606546437105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3756192088048977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.025336764519986836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2488991780319787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18942032045127782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.004974854111959304, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6284055907761597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3437963872211163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21036479344637682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.435628612874352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.079850819705671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4347849085881303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595156819173847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26767660762903034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5306947705881165, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7717118169607969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.002734077283602, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10423752345735005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8563426813615036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7922976246169107, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9725081578858936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6311222266093564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8571828251185422, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7456973152762134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1812863678658294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3325797919255766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7108922334489072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1645603328998284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7609738956949073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0752728555518964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.028959334186337782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8868880640050414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09973719866759545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.074839016337937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49659725379295316, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25863529208023417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.681123425194775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.265344000717748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.079850819705671, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.608195944262738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595156819173847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5020838664446281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5281852627951859, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9855810818904431, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.061358942972665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07811055361007635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.609578793074031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2021663986391955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4679684516145288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.164413831659128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029660525976620722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5015600934725715, enabled: true}
species:
  - id: 0
    best_fitness: 1.0651963227546797
    last_improved: 87
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9830
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5420545689636017, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5493848906392733, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.504038970191345, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1963057130023167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1486391033530983, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2568428342506076, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5362008642057614, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5049829973293272, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.47002760911523855, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
champion:
  fitness: 1.0651963227546797
  generation: 87
  genome:
    id: 8765
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
history:
  - [0, 4.7653047352990874e-15, 4.765304735299087e-17, 4.7414183456072775e-16, 0, 76, 1, 6, 10, 0]
  - [1, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 100, 1, 6, 10, 0]
  - [2, 4.7653047352990874e-15, 4.7653047353006637e-17, 4.741418345607269e-16, 0, 200, 1, 6, 10, 0]
  - [3, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 300, 1, 6, 10, 0]
  - [4, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 400, 1, 6, 10, 0]
  - [5, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 500, 1, 6, 10, 0]
  - [6, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 600, 1, 6, 10, 0]
  - [7, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 700, 1, 6, 10, 0]
  - [8, 4.7653047352990874e-15, 4.765304735299087e-17, 4.741418345607272e-16, 0, 800, 1, 6, 10, 0]
  - [9, 2.79554718335983e-10, 2.7955948364071827e-12, 2.781533848754753e-11, 0, 966, 1, 6, 10.01, 0.01]
  - [10, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1000, 1, 6, 10, 0]
  - [11, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1100, 1, 6, 10, 0]
  - [12, 2.79554718335983e-10, 2.795547185039573e-12, 2.781534327264945e-11, 0, 1200, 2, 6, 10, 0]
  - [13, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1300, 1, 6, 10, 0]
  - [14, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1400, 2, 6, 10, 0]
  - [15, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1500, 1, 6, 10, 0]
  - [16, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1600, 1, 6, 10.01, 0.01]
  - [17, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1700, 2, 6, 10, 0]
  - [18, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1800, 1, 6, 10.01, 0.01]
  - [19, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 1900, 1, 6, 10, 0]
  - [20, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2000, 2, 6, 10, 0]
  - [21, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2100, 2, 6, 10, 0]
  - [22, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2200, 3, 6, 10, 0]
  - [23, 2.79554718335983e-10, 2.79554718335983e-12, 2.7815343272818316e-11, 0, 2307, 2, 6, 10, 0]
  - [24, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2400, 1, 6, 10, 0]
  - [25, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2500, 2, 6, 10, 0]
  - [26, 2.79554718335983e-10, 2.7955471833602277e-12, 2.781534327281824e-11, 0, 2600, 2, 6, 10, 0]
  - [27, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2700, 2, 6, 10, 0]
  - [28, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 2800, 3, 6, 10, 0]
  - [29, 2.79554718335983e-10, 2.79554718335983e-12, 2.7815343272818313e-11, 0, 2913, 1, 6, 10, 0]
  - [30, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3000, 1, 6, 10, 0]
  - [31, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3100, 1, 6, 10, 0]
  - [32, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3200, 1, 6, 10, 0]
  - [33, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3300, 1, 6, 10, 0]
  - [34, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3400, 1, 6, 10.01, 0.01]
  - [35, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3500, 1, 6, 10.03, 0.07]
  - [36, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3600, 1, 6, 10.06, 0.03]
  - [37, 2.79554718335983e-10, 2.7955471833598364e-12, 2.7815343272818313e-11, 0, 3700, 1, 6, 10.24, 0.12]
  - [38, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 3800, 2, 6, 10.34, 0.17]
  - [39, 2.79554718335983e-10, 2.7955747688443936e-12, 2.7815340501726755e-11, 0, 3900, 3, 6, 10.7, 0.35]
  - [40, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4000, 2, 6, 10.5, 0.25]
  - [41, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4100, 2, 6, 10.08, 0.04]
  - [42, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4200, 2, 6, 10, 0]
  - [43, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4300, 2, 6, 10, 0]
  - [44, 2.79554718335983e-10, 5.59109436671966e-12, 3.913766056703769e-11, 0, 4400, 4, 6, 10, 0]
  - [45, 2.79554718335983e-10, 2.7955948364071827e-12, 2.7815338487547544e-11, 0, 4500, 3, 6, 10, 0]
  - [46, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4600, 3, 6, 10, 0]
  - [47, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4700, 2, 6, 10, 0]
  - [48, 2.79554718335983e-10, 2.79554718335983e-12, 2.781534327281832e-11, 0, 4800, 2, 6, 10, 0]
  - [49, 4.680541802257539e-09, 4.960096520593522e-11, 4.662574056064746e-10, 0, 4917, 2, 6, 10, 0]
  - [50, 4.680541802257539e-09, 4.6805418083156586e-11, 4.65708029203775e-10, 0, 5000, 2, 6, 10, 0]
  - [51, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5100, 2, 6, 10, 0]
  - [52, 4.680541802257539e-09, 9.361083604515078e-11, 6.552758523160562e-10, 0, 5200, 2, 6, 10, 0]
  - [53, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5300, 2, 6, 10, 0]
  - [54, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5400, 2, 6, 10, 0]
  - [55, 4.680541802257539e-09, 4.681033614086454e-11, 4.657075374910432e-10, 0, 5500, 2, 6, 10, 0]
  - [56, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5600, 2, 6, 10, 0]
  - [57, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5700, 1, 6, 10, 0]
  - [58, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 5800, 1, 6, 10, 0]
  - [59, 4.680541802257539e-09, 4.680541806518579e-11, 4.657080292055809e-10, 0, 5900, 1, 6, 10, 0]
  - [60, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6000, 1, 6, 10, 0]
  - [61, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6100, 1, 6, 10, 0]
  - [62, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6200, 2, 6, 10, 0]
  - [63, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6300, 1, 6, 10, 0]
  - [64, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6400, 1, 6, 10, 0]
  - [65, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6500, 1, 6, 10, 0]
  - [66, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6600, 1, 6, 10, 0]
  - [67, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6700, 1, 6, 10, 0]
  - [68, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6800, 1, 6, 10, 0]
  - [69, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 6900, 1, 6, 10, 0]
  - [70, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7000, 1, 6, 10, 0]
  - [71, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7100, 1, 6, 10, 0]
  - [72, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7200, 2, 6, 10, 0]
  - [73, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7300, 2, 6, 10, 0]
  - [74, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7400, 2, 6, 10, 0]
  - [75, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7500, 3, 6, 10.01, 0.01]
  - [76, 4.680541802257539e-09, 4.680541802257539e-11, 4.657080292098615e-10, 0, 7600, 1, 6, 10.06, 0.07]
  - [77, 3.066389824472882e-08, 3.534444004698636e-10, 3.081703802612147e-09, 0, 7717, 2, 6, 10.03, 0.04]
  - [78, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 7800, 1, 6, 10, 0]
  - [79, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 7900, 1, 6, 10.01, 0.01]
  - [80, 3.066389824472882e-08, 6.132779648945764e-10, 4.292945754262028e-09, 0, 8000, 1, 6, 10, 0]
  - [81, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8100, 2, 6, 10, 0]
  - [82, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8200, 1, 6, 10, 0]
  - [83, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8300, 1, 6, 10, 0]
  - [84, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8400, 1, 6, 10.01, 0.01]
  - [85, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8500, 1, 6, 10, 0]
  - [86, 3.066389824472882e-08, 3.066389824472882e-10, 3.051019352622105e-09, 0, 8600, 1, 6, 10, 0]
  - [87, 1.0651963227546797, 0.010657422656104759, 0.10598516114358315, 0, 8765, 1, 6, 10, 0]
  - [88, 1.0651963227546797, 0.010656126172786894, 0.10598528561949765, 0, 8800, 1, 6, 10, 0]
  - [89, 1.0651963227546797, 0.01065196322754681, 0.10598569591930793, 0, 8900, 1, 6, 10, 0]
  - [90, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9000, 1, 6, 10, 0]
  - [91, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9100, 1, 6, 10.01, 0.01]
  - [92, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9200, 1, 6, 10, 0]
  - [93, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9300, 1, 6, 10, 0]
  - [94, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9400, 1, 6, 10, 0]
  - [95, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9500, 1, 6, 10, 0]
  - [96, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9600, 1, 6, 10, 0]
  - [97, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9700, 1, 6, 10, 0]
  - [98, 1.0651963227546797, 0.010651963227546796, 0.10598569591930794, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 e26e0bd828f823e3
