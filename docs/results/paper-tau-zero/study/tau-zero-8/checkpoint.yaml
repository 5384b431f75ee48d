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

rng: 3378856247116647126 4310526153354202536 4998659144016910934 9166742409014181479 14361774783874805164 18226327215330364436 43998736353503351 8004471267631351179 16195816128361342620 17655202177672611987 2638025784508599682 8644099539248205607 14381012006050941182 2756210399407843398 16690839264357173096 13941034833854685194 42206819873410071 4144145229063525404 4172818615810716199 9263978034754650092 14112622563065301831 4007760576063838021 13956791444178188567 6769727672867502548 8834872493529972532 716969492547074011 2487921016665190166 3328991073102667107 8696410345015145430 6595373510194111542 17977598904703362919 14701257008511384489 3898822918862465759 11108532112390308632 11037740967735149298 15984554596386003830 13871549371681510955 16197482167798316490 4552684388350000109 15200011491405101545 866337621031602378 16773713617541898040 11529974967353222993 7246237574926660936 11018930188878070134 14494354534376569273 17454916200765430631 16006631869035329950 8377488445952982645 12716647755067008403 12414777456963284659 16781470787472141851 3054338519564022160 15295346514856635439 16395119999878839467 4260900969080977689 14957295257711035582 1093229968578460438 5325011675743107092 3389450248737541112 4728829132731692795 17879062178246616475 15404175475445739775 15135859196463848109 1637946485995826295 6594517347681499159 3261030871576130045 17231317587312287387 407255391212705221 12902120728548349608 1368383802886062730 15050898255572068442 6000480527283510757 6155311924565604071 17542077650218707596 15267042795731660759 12746310707635462421 1952074413522903130 13202104161132926650 15119818412545631592 8154769423316585805 13762971523687302910 3194027488246391933 3139439818735679368 17094398006863766690 13118115932843201619 11489280038523351883 9412870953537497649 7168566544274735965 14590609048164714460 17351137330977789524 12944098944611827785 5679424798223104615 9063976239764821079 4464635488741117175 9604544684573796825 13235817027662305704 6492997996250364114 9724861908666001215 16051719068452130478 16465549854412117607 10947194228712707949 16497809736292013295 6850605347007509210 17042979819469589519 3378019009879560157 14726973305850630316 10006619921877883257 10156970046181340527 16292161483457544684 845922740175490401 6695268304110441180 6946780927247525973 9165476804574511596 9402150344712589164 8183136713473511088 11791442002804947155 10514683250858449955 11752649147269619457 10771039915148017716 3476548570837601308 1604513197434859148 6323742584491760390 1447413803497893894 14675652478945883919 12006082855705193570 122310240456640341 6107031076432552754 10940811188738336858 5945372424545729996 12914465420152534216 17937157856034536415 4148017298492077488 17745622095367981998 14422703001877104115 2491698372940636939 14297924837624636244 14849683489861294008 2681244987734700583 5162639494510778427 7674964239451296518 18295017337356171545 3066990897028270783 12163532919588620001 12438533124649320778 9119382694998365317 6183841486632679393 15652675624578588745 17042919094627168116 9342920440965048074 18381057091629032265 3153637892540060068 1438160302428014561 9490527932150778149 11236159743183651110 16107221260123382892 1854578283884263607 15840665678947388496 11631728103042907772 3408559413462716977 5423764174883279122 13901533910803297865 16620591985382467367 1540795827383085603 7128825297652349889 4730497227674282073 12231477580209178091 8227220052272855908 2671484844841801501 15143677571137353152 14349464566179824233 16022594734632235224 8922633018894192968 14915307491712599438 2752278974476655965 6380871658034955080 12173711685250297058 5586321995289675634 11437429993154401576 5851843457853336719 8320816881850635819 3225968617863267309 12407565686581432094 4735311606105196159 6328034091789948388 2614650325012977218 15607123726769258024 6123271766837874772 15506807978928547964 5046442231880198199 12625227476964545196 12090757105334595356 10301345871966636409 10318842490051271878 4738294198212253780 1402214050324419979 18051095640977427643 8189232198550611450 15808081034218839538 4891066623377888931 9381462282537346078 7193122968124385227 1108803323783750478 3733272397673075556 4384820563728447771 1203738397041829786 7124236677765454525 17854312509724642878 4604721739553367546 4643492682632567233 17697871347394226286 13321455196394397427 8566726548046445698 6770822356774968954 3540084576111768235 9878160528937529220 8909696911742529654 14487416354841552100 5630634538257074838 15928742218177720213 4093661685365542696 7253865625164411154 7143564234763717506 16458069978035155774 3867555463747549773 7840250751241067267 10944405452672122268 16294673216769157704 7814823399939108295 9320222218941155510 13078969672787408750 12092792397020920398 7421552687834432652 2942670737670797288 10404753526114808601 11484524586564380014 1593350526491281678 10866269582849562992 13551861335458324705 14847406315949812761 18121371486982438106 8789527388062031035 5708920582837399029 10714101748274901273 402610678429682745 13902461026339543144 8995079651753300725 5868716075773984585 12459330776277075486 549703967942178046 8984938322063505176 16863795881722135608 15685374734090046698 16137280277057326984 3333921845704879073 14093243503154136252 7242541833646064536 6456723697367368993 9631135125840223990 15788992249561608587 7836061257616797641 17248836177563827729 7813869028558166427 2153750364056007721 7906180657828261193 6657768946111309456 7978382830615340729 11874881237033810368 9680300823636451933 10849845251268369777 11076242495874360751 9852012246374997251 4178369895774553444 8094124805970078088 17614192338202011164 4715736878352590481 5822188447504589666 18214263614026626686 15741981727825528938 3243963172621498959 9577323190143379632 12722057461685144861 6877299735750323686 2528373765624431776 1459307482892379011 18434431024775176012 301422874826476869 6672573572663582258 11669817962189549260 2421196953705804310 17138169241764164082 4335040379682775318 10729035185116864891 6360333150152679696 4235318436328358054 664735303240794365 14552321557560763784 7973984274971848985 2747168928751344739 893315403391336284 17136479521517122274 14516738682123267069 2981321895262606957 11309277902343924815 10653112365433908999 222095501016442358 1964446823767221601 4057540776424624165 16655149103066018943 10555243900717153679 10088102921898276983 17021620269254017287 201
next_genome_id: 10100
next_species_id: 117
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 8, 23]]
  splits: [[2, 8, 10], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.049719294249232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.266014163433354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18961635811505773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8139136592667651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662249272721074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.943785353637643, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22467863023442483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5901490425154676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1270991679958298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.114884967136959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749460661321495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.122489305131395, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3351240477858926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9350617238178212, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6799200115896644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35644473447916947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8517177139287562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.623686624362564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.041416967585681363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 7.037823434754976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.059154491401849585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2437949619624472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26971912180654617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27817182352448255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662249272721074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6607271246174105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3822104959595435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.195558201798668, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.571454453509216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.761877728932032, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0855575278804555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3490013198261051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08329197460540727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.16967188403555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3468153569734604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16125118409831637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0993098127602943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.012850633513611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21907295690448286, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0335786707167602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24701416457966374, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1992318994908224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662249272721074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.673604123199364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33873546977007063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05273597518667206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6104604892195098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.030054208556917983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4881712465851348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.3465778431180535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4603110168879052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5199818800787022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.59826583726157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.426122261225772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6906282413242437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1116297809671214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.101344516413573, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662249272721074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17320376891628866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6357707213534622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2923885041379466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0165804995084815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44176491560013437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5589453582297446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.935382032621481, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05607298674692879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.279687507885036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.037448137567544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2298605713889434, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05410200320369857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5507479683002755, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36339602619088524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.063576255118469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4129412838945092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6011962824955762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.46664749003924955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3825527566262386, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3995379132622534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.38591719548265, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6183714176026932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9940858783212813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.896267823472408, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.820282772334303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3593099284072454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8188750725539411, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.048313258412368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9522261484317907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49205813851837454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3037460961707192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4105347030879214, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.012771769803016697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42973084896413405, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2707174277959272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3425833599790493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23989755515722466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7328926763466386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6030912776937272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.473682706916022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2989480481878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3519035163076816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6795840174345981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21579915020793217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.45180471170791897, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03152248821081555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3668050735661086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24672722056047444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1369515209544645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6323437261873208, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.173383126068356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33763856382331536, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.123823829131746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28161861819409534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3509438176582824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43251602483007356, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.358609798942127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2753080288637122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.473682706916022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2147433178261745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8118621892815124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4203752489832702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6334533942358636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.110375898444412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2564287998961294, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.414917288330903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3593099284072454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08765051886074715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9086225005658852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8794959741007239, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6091728398861852, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.023918119016296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0828890176553028, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04711685595983872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641411125468341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36861287172592627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6023927938972267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32484794108977394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988144343651271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1540367441160226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2308945917086611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5572608471702378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6208962440748724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5035728332122879, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2180880614193175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5082935799716902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8402013693415864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4281623690636319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.259873739602289, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1501373000837061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9471140061044954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.054639607163786186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.6387686706737035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2962306476055958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.30811459553965326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2436851531468027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.683646695424384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38419694179724273, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04711685595983872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.569285886567937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4896009221559159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641411125468341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36861287172592627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.170466263836141, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9265691855032587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39301057155609903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4493084549094198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2308945917086611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1394132928512686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.035655704525442644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12800615420532402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2180880614193175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32485045646442345, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43391937914344125, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8588188457046226, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8872818112080405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2308945917086611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5572608471702378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12800615420532402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6719724527796416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2180880614193175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3013882408594344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.303533056520513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4281623690636319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04711685595983872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9446227424967109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36861287172592627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24557638690883482, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.169605127699838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8484212669249542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988144343651271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43597308007869645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2308945917086611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9593681081013516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2183982527824435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1679891611764073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.362497487423444, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12800615420532402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3528629932796434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2180880614193175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7112091395159963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4281623690636319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6503951072377894, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8399935864630281, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988144343651271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1334809742042675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2096051228161773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9808276224773436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12800615420532402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.752112924187712, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6139156301563684, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7444755878450464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.493291679516442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0912862475942626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1718074467796732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.458527894744055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3513562517862207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6735788220635459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.103289995864928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545240094573177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0806272702576636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.345569815520474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9704865667602489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7139776103500601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0231227208349698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2920612425423148, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.975177678301668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01081272053564808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3493915242839962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1683142909749482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0912862475942626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6765035580377385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.458527894744055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7139776103500601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1808489664020556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3513562517862207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5723968096413729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.655999615398389, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0428292204388059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0467550029553987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0912862475942626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1322705551188068, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.050896585535006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.458527894744055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.243732997471231, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4472924290863474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3513562517862207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6735788220635459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9714675702042999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4045606564369685, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.140240726700952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.345569815520474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3627938232683812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6756675965206125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1256151421380018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2626785571292194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7139776103500601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0231227208349698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.103289995864928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.411655766794804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8483229043875904, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6167212287482404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0912862475942626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6090214324253013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1718074467796732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41877808232952296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6831107307510189, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6735788220635459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2558165771325567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720367455864632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9869796308357586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.875990055111888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8845067494500949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3349388917410203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6130468148547649, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5786205437665469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0037683067844594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7696769321583339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.507908797077132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8441732175397935, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1802119646194806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9261965559017273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6367352848851437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8613663378021066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0037683067844594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9739819233096427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.0834764931736105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1653962592378557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4097782872739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6367352848851437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4979082381257336, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0037683067844594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0405286883904505, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27665069723462743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.486832602787101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720367455864632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6438974013498372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7671526434972629, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.515460671430534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2463470945910746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.841096303488924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.202206692488609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3292685001865328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8364921345371079, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3143799120189664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.390765421698091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.008909759045724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.134327529331415, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9532647844044373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720367455864632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6367352848851437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09381734403063313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8159766534639226, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3772022458225806, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0808431462278945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9669185482525717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6290140244464368, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7373939024640022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2902157491023175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7373939024640022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8526621607275495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0934065444378038, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7810940013966974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07346987447116216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1944973396317371, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4259987724998852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1729654901426687, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.786366735756137, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18178947251028976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.341777947692547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5998799554069976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06982995173776652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7810940013966974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42145781873870536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.341777947692547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19764507726040637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.61750817393849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7810940013966974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42145781873870536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.341777947692547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3334827760947599, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2047905519837045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06252779081706872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7239013426274674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06319743392423993, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20120216758412224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7975581134391778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8735333126581251, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20884063444316991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1225189625307233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.200601314863079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3605449658054678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.142767383549923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.6023935631915953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4071553801349991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.635689941574545, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4734737261538043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7190761676694992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1470207465720677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9193380651148515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1349700607956383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1161832587790075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0650380167140057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5231857244032707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3889112431858823, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.16501625249832674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.222230874498894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3427759505521764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0363023930538662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3105435825133234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.275001806198211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.184037952091718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2546734245001485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3213018202496142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.286615875320633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405785375939577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6276500064026838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.693867088073716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15334157956284078, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.042681790544849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.25972930965209556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9068500935095749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.26589628283621, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7386328032864625, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.779570481473754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4811125101271788, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8307414976381156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4880152617072755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30124130454478687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20126781578450026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.645067043425357, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0244902589828886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9931637366230288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34067611853535706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3590265233907766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05889764805856146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.11828336402906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9765516624693198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29619758845805905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1397219099983071, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.647838678514013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3614555382175433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8699110714725293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0762145884087726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9190459304339815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9514490509363619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8723162552832019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0922735977879343, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1423849806312762, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6609951487921704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.049556599360433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0910921263819409, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8051492693315365, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5944637484060176, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.672295602459261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7177690613267729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1565268516471068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39973523005372724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4034193275860243, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8395382791580248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11438775943606538, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5386819609756625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06512949621833065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.626864162282763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.371348458305927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4542652785399013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8216412646118929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7177690613267729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8324861902986624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24804622686693567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39973523005372724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.23834658410673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3919760934329619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318224109020257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.371348458305927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.978464006314761, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.945063560023234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47012470215645036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7177690613267729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7268763341079274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8443384150450381, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2886353579488552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9324680413486277, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3340643849422245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.180523614649553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.35434195101021, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7650317398343915, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.009879220306315717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5823446717138694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7689807678072089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.706807678206424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8157152853200855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2055824477454684, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.615432849592462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2645046297418377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1532449342223527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8311108411568029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.553769596464861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5552686272961957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9852363487519598, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.207527845447566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7614723599978808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7478273332562473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.571654150794756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0443584505814838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.383785250872708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5069494515299195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6397486929361386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.009879220306315717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.677974769291159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5823446717138694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.778197522625958, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0709627450751746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7689807678072089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.706807678206424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8157152853200855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5642148582439386, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.009879220306315717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35216603591902546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5823446717138694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1022221937872145, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1068603749439333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.706807678206424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8157152853200855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8575640870436053, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780583475855092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11962910826688716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2415448760697902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5553693991039403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4349202541061565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745773425872772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.808929643083874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4326762555602276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0618851492210983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2381640334657697, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9697495694694259, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.732238326938294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2654244385007105, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5553693991039403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.259383207053389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5321249227367075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7881481373310635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0132377729860427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6589739711965588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1064360018996393, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9431553138257205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7786475038362464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1115187558653617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5282631913582345, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8901484640416775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8413153740313914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0589239858628061, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6089416816402868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36195332516444456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.182656914315999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07240086008464741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30318858318283565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10335165848475136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7012258271464258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6688236499306337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0322868707577935, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6643995991594522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0324732620869348, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6245347803333217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07946628708946463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.115106624767578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6939005820658832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8998774010226185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9967805996318475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1388760249443277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7016695555380507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.247594379576759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6823885463403015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5284085657463993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7284586433673479, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3711284761593192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.141024613593272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1390948899888993, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2228597146528488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17267973801506664, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2419649820456914, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5132590409793026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7799429967456443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1666603687914767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5366250975063027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8419851992863244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5401915320641457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2626807076332993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.573538151544222, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29412031793423266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6566335114010324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18969369515837922, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9266216180130621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6247313552567206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2584156197309755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6241969138158523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0501898634551945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6406020511218956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6750511250590924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9930170332881516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9380786445879655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7648915496956115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29080885954044516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7917407980587545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.078831057828929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.289192222284544, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3269787796711587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9179625904970496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9941949961206382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2866432267307704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5778245251581302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3929459296542779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4152561976888318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4572117182615387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7993131229984578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.540201584876751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5645864487565413, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8195511522379069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05659748416390968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9093668297329842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7046049300635325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5275514218759121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5232596275808988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0322509516663716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02986232282956651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27387159873334177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9511765757498014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3881354204886716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05659748416390968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9093668297329842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8998155213620911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7046049300635325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5275514218759121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5232596275808988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02986232282956651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.033410555064422365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.677879507739348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9511765757498014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6075437396189205, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6699343091554253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6675687622572997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37903990241666385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9397517499709489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1627984471353159, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07988231562390175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5232596275808988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02986232282956651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27387159873334177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2078997563834657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9511765757498014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.013599642965985925, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8195511522379069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05659748416390968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9093668297329842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7349356489580415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7046049300635325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7944183558919721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5232596275808988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7797876050249195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02986232282956651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27387159873334177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6586381064179916, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7864172961954823, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9511765757498014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.336412044587392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0553540842966265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3141497563861981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22803837736458155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.844209491816797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5210319177663663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.782120204111572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8736741581446101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49947832673741344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.0564359796093012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.142677230194743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0125717834416523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.016753251423758456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.369098367401903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.668120816759151, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0553540842966265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8983562808653982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.112132063731711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7258223303527087, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.440071722208262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3469656405149015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.47014290673865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.778173804980414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43297770543170333, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6448762006096351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0553540842966265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3848091946151152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4464155065195515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.559481129554131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4029746426351756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.782120204111572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.440071722208262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3469656405149015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4704221732199283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7962659729433876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9491546842287863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8552020299310451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43297770543170333, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0553540842966265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8455464908674601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4374925338056858, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3112147339667057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.782120204111572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.64590628191044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3469656405149015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.946847397685464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2151866060498393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.743522161236569, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8540115353214457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3208347352095699, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8504685179303788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.575741814410139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8958071469456756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9640141294688125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6673997869868065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7895193148194453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5487769452880027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14919604361491956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.651931308017625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3304267860835362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1485963566944325, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1571233249729921, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.894137413189335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5668462166623982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.40421233117853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09568571003264958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.349853825122453, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5381245258471852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29709118394587897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4061743016790609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.573754380892776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08846102965971903, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16793829073780212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.052429380401048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7548569080899648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5373039794960297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5984968052269662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22103062349604793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5835982498731108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0985890646818404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5120606266879855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17489926547792492, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.139425919592323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22251936560216384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
species:
  - id: 54
    best_fitness: 10
    last_improved: 70
    created: 49
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9906
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.694142003821153, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7010488132998518, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9068833898964467, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.36199430866596627, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6906118267785724, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2692552100116448, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5830155641538185, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3211521234341748, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 86
    created: 69
    members: [10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9909
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3593099284072454, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 83
    best_fitness: 10
    last_improved: 86
    created: 71
    members: [10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6670289633496009, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.28543975824012735, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.737536302458837, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5235700579821654, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.5701158830565767, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.8808228839093104, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.303533056520513, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6020920821115684, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5192779450329541, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.34102077349131593, enabled: true}
  - id: 96
    best_fitness: 10
    last_improved: 89
    created: 80
    members: [10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8446055829964645, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.493291679516442, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6484797632660471, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5000021575228231, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8008702821980114, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.6137629746206108, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.34976159462901424, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.845614680261056, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 98
    created: 81
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5342295813923037, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5466835551667828, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.895143397065918, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.17635126402727763, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6492592394929213, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6728695638882976, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6556913341663022, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 98
    best_fitness: 10
    last_improved: 97
    created: 81
    members: [10044, 10045, 10046, 10047, 10048, 10049]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.327441020052624, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8831272509511358, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2832823659533026, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4076750027713789, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1236753409890459, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.39842600422400604, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.0794770898567325, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5076363511137382, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08874230461318855, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2758337117012991, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6870622818819434, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5109521228546812, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 92
    created: 82
    members: [10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4273643533697165, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.46122930962890835, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.086077604779101, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4340689353836109, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.295882747975057, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8266432660673414, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.4603850508034406, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.015592202910239328, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 5.774249962818622, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 90
    created: 87
    members: [10061, 10062, 10063, 10064]
    representative:
      id: 9954
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2979436527398502, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.050636513448883, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6302933137361433, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.964182300476403, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.278346414762972, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.06096694559968174, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.1163714928367225, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.879496613814472, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 105
    best_fitness: 9.240334992499134
    last_improved: 95
    created: 88
    members: [10065, 10066, 10067, 10068]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0174296324106826, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7196593887945586, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.5934444285433877, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08648004333205561, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.7042975844759032, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9012627255240746, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.456466430217833, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8710674629019337, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.000666110816112, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.18791269078605577, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 106
    best_fitness: 9.973984274400488
    last_improved: 98
    created: 89
    members: [10069, 10070, 10071]
    representative:
      id: 9972
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.39306054433027415, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.4286924827832714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.36688820875732564, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7533322995704277, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3243055037023486, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.030354331492845166, enabled: true}
  - id: 108
    best_fitness: 9.304427610898184
    last_improved: 96
    created: 90
    members: [10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 109
    best_fitness: 8.669371113767381
    last_improved: 97
    created: 95
    members: [10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3492482908993013, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5623071028203454, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5556823109799676, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.24376110777364945, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.013654377400781, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3740106780171186, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9845399101339594, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.3038434868740227, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5374768636407405, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.5127558213279064, enabled: true}
  - id: 111
    best_fitness: 3.4190091737761925
    last_improved: 96
    created: 95
    members: [10088, 10089, 10090, 10091]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7908543840472964, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.326400213609103, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2185754091767276, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.348294510378778, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8736822149188708, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1788847809473624, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6945655471845347, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.031124610659137852, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6740922130049984, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 350
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.910933765041497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6490966659104778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8494488872887944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3545192567076528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2208895130857385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9045004123713833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6477506716728274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9230355364291258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6135647414761518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.616667501772661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8927648175116294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6816185285682046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9345125287548075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5569567799143245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8060551337866324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5507819215121417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37624025726106014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0076580308881557535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24442203661709794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9806958416131994, enabled: true}
history:
  - [0, 4.754654110069066, 0.07880382941683232, 0.5059247707670532, 0, 81, 3, 6, 20, 0]
  - [1, 4.754654110069066, 0.17345738422500862, 0.682145346599002, 0, 100, 6, 6, 20, 0]
  - [2, 9.846731364303048, 0.6884892476448191, 1.9179138055881024, 0, 227, 8, 6, 20, 0]
  - [3, 10, 1.3121557052019939, 2.2179996795462724, 0, 350, 8, 6, 20, 0]
  - [4, 10, 1.6662990532293274, 2.472145372993848, 0, 451, 6, 6, 20, 0]
  - [5, 10, 2.4210792989697394, 2.948929744246788, 0, 500, 6, 6, 20, 0]
  - [6, 10, 2.957441081091762, 3.103336032926213, 0, 600, 8, 6, 20, 0]
  - [7, 10, 3.129622306243824, 3.3340767434579157, 0, 700, 6, 6, 20, 0]
  - [8, 10, 3.0688075236185735, 3.414823318395653, 0, 800, 7, 6, 20, 0]
  - [9, 10, 3.4983688272628655, 3.632938086254212, 0, 900, 7, 6, 20, 0]
  - [10, 10, 2.8545374080273933, 3.00584783009771, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 3.2349428989646625, 3.355006016809406, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 2.6315193701022963, 3.120622224669495, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.801230215193493, 3.3328408608426683, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 3.050001662076543, 3.055276979349094, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 2.7604219773337184, 2.9039571022264, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.46501442939411, 2.952900235141214, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 3.047460828954256, 3.3870410706920384, 0, 1729, 8, 6, 20, 0]
  - [18, 10, 2.8805532715547133, 3.2801938909904713, 0, 1827, 7, 6, 20, 0]
  - [19, 10, 3.0895407211176926, 3.100570124064105, 0, 1920, 9, 6, 20, 0]
  - [20, 10, 2.9061725239873244, 3.2644138257290285, 0, 2020, 8, 6, 20, 0]
  - [21, 10, 2.628411026395608, 2.9147285819446576, 0, 2110, 7, 6, 20, 0]
  - [22, 10, 2.643654669448971, 3.02314497177874, 0, 2216, 6, 6, 20, 0]
  - [23, 10, 3.1979515644437386, 3.1576394466381354, 0, 2314, 7, 6, 20, 0]
  - [24, 10, 2.8423354773179184, 2.9911927256163247, 0, 2411, 7, 6, 20, 0]
  - [25, 10, 2.3968955775363923, 2.952080970014558, 0, 2515, 8, 6, 20, 0]
  - [26, 10, 3.08878378990351, 3.296271269720191, 0, 2635, 8, 6, 20, 0]
  - [27, 10, 2.9907416060234926, 3.4788738745774626, 0, 2725, 7, 6, 20, 0]
  - [28, 10, 2.6086269129729898, 3.218154512697189, 0, 2817, 6, 6, 20, 0]
  - [29, 10, 2.5888041042967593, 3.1660785309528476, 0, 2913, 9, 6, 20, 0]
  - [30, 10, 2.9630539158039646, 3.0563840919493765, 0, 3007, 8, 6, 20, 0]
  - [31, 10, 3.027520985334972, 3.171862809875339, 0, 3112, 9, 6, 20, 0]
  - [32, 10, 3.422698027489543, 3.334946372626881, 0, 3212, 8, 6, 20, 0]
  - [33, 10, 2.4743766833747576, 3.1116387152033367, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 2.0427060443384493, 2.683993761832816, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.9820533049926428, 2.7422748724098183, 0, 3504, 6, 6, 20, 0]
  - [36, 10, 2.078665902686252, 2.735767390493706, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 2.2928623692342343, 2.925034365123458, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 2.4124884422201465, 2.952382901242134, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 2.2285174325938333, 3.146777916114755, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 2.2636401421806513, 3.048998488041044, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.2760192311982577, 2.929535146971189, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 2.797832928061017, 2.878746730115196, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 2.224610761054832, 2.900752627143888, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 2.4824278855293453, 3.157756054585361, 0, 4400, 4, 6, 20, 0]
  - [45, 10, 2.131497992237933, 2.848954306242304, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 2.5783744936434, 2.8920957404220426, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.7239621679425943, 2.942648775679847, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 2.5047685868381873, 2.919227346899216, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.148252718920887, 2.913487320335516, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 3.0163528768340857, 3.1159862147545274, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.7975081253912024, 3.1322260958355774, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 2.9673547922587447, 3.5444597649193335, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.06390236182075, 3.415437264254522, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 2.3501025522361694, 3.0332474825449682, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.80511709090205, 3.1793485658317757, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.0993462646203227, 3.3464549306566838, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 2.7446715502198606, 3.3641930632965495, 0, 5700, 13, 6, 20, 0]
  - [58, 10, 2.613839873062363, 3.1413337595688122, 0, 5800, 13, 6, 20, 0]
  - [59, 10, 2.5938619255074924, 3.2150412706900693, 0, 5908, 12, 6, 20, 0]
  - [60, 10, 2.6458258489314983, 3.022068997855847, 0, 6000, 12, 6, 20, 0]
  - [61, 10, 2.90682893682947, 3.1782121781889288, 0, 6100, 11, 6, 20, 0]
  - [62, 10, 3.080905987708565, 3.177211963040603, 0, 6200, 12, 6, 20, 0]
  - [63, 10, 2.8517538639604836, 3.2345185540249872, 0, 6300, 12, 6, 20, 0]
  - [64, 10, 2.7276211125397585, 2.9625602960447077, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 2.921489888383322, 3.230936960210621, 0, 6500, 12, 6, 20, 0]
  - [66, 10, 2.9095779868620344, 3.122001470161012, 0, 6600, 13, 6, 20.01, 0.01]
  - [67, 10, 3.4767069580288386, 3.4109163003996534, 0, 6700, 11, 6, 20, 0.02]
  - [68, 10, 2.7976102523209083, 3.154807860823888, 0, 6800, 13, 6, 19.95, 0.05]
  - [69, 10, 2.591827773385225, 3.1156324897202405, 0, 6900, 15, 6, 19.97, 0]
  - [70, 10, 3.0566784388120385, 3.1630900084604683, 0, 7000, 14, 6, 19.95, 0]
  - [71, 10, 3.225026602250462, 3.3194045256884896, 0, 7100, 13, 6, 19.92, 0]
  - [72, 10, 2.6719049621532975, 2.9304078279473034, 0, 7200, 14, 6, 19.9, 0]
  - [73, 10, 2.83035993780635, 3.0120690401784938, 0, 7300, 12, 6, 19.98, 0]
  - [74, 10, 3.224027202493186, 3.302800086300093, 0, 7400, 13, 6, 20, 0]
  - [75, 10, 3.022060981211465, 3.292664845311664, 0, 7500, 13, 6, 20, 0]
  - [76, 10, 3.342636044569372, 3.235359441744411, 0, 7600, 15, 6, 20, 0]
  - [77, 10, 3.161981115903298, 3.4483381367674473, 0, 7700, 15, 6, 20, 0]
  - [78, 10, 3.3486797778440156, 3.645051618697234, 0, 7800, 14, 6, 20, 0]
  - [79, 10, 3.70438809167956, 3.528530616554302, 0, 7915, 12, 6, 20, 0]
  - [80, 10, 2.93354237599933, 3.3160218034555586, 0, 8000, 12, 6, 20, 0]
  - [81, 10, 3.36707755809855, 3.424465153126869, 0, 8100, 14, 6, 20, 0]
  - [82, 10, 3.152541487152841, 3.4023311986788336, 0, 8200, 15, 6, 20, 0]
  - [83, 10, 2.147825038578637, 2.720346058229217, 0, 8308, 15, 6, 20, 0]
  - [84, 10, 2.9063456919865263, 2.892231388915334, 0, 8400, 12, 6, 20.01, 0.01]
  - [85, 10, 2.8971218540238253, 3.1635778358712723, 0, 8500, 14, 6, 20, 0]
  - [86, 10, 2.9292464507784963, 3.0614992479975527, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 2.4797370550653786, 3.222020464693995, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 3.329675133525051, 3.622345108408494, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.5290746211847313, 3.7098514241084164, 0, 8900, 12, 6, 20, 0]
  - [90, 10, 3.569479770777681, 3.5693684840232622, 0, 9000, 14, 6, 20, 0]
  - [91, 10, 3.4195425997104145, 3.591223523454765, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 3.6755700818978827, 3.619162841870065, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 3.6393260577899973, 3.7037947834186498, 0, 9300, 12, 6, 20, 0]
  - [94, 10, 3.8310152066015233, 3.36825233492003, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 3.476853065379436, 3.58944193723297, 0, 9500, 14, 6, 20, 0]
  - [96, 10, 3.3427715776597684, 3.277925152673285, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 3.5697901875695637, 3.702435471445343, 0, 9700, 17, 6, 20, 0]
  - [98, 10, 3.6884873129485323, 3.6561608928550346, 0, 9800, 14, 6, 20, 0]
  - [99, 10, 3.2349254614432725, 3.612737335096825, 0, 9900, 14, 6, 20, 0]
# checksum fnv1a64 fe3e7c30d87060d7
