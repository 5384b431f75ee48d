taugait_checkpoint: 1
generation: 100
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

rng: 5052945111346696146 6146794892129594654 1686682320244962422 12572412501378678511 15368694189439419027 14407794365379252015 1063326674376782715 3027652150633195227 15984709070504913378 4799651596743904912 10927237705451311802 8294032005207288410 17318361321332909925 10940082640717314118 9694852388340854881 15296025686716934988 11395634922570100613 3336766726696404372 13501940819990024689 12293481840657957938 18330986219236484832 3571447260200896895 1979964983398799824 10215690475379549803 14471338455954564168 2888234456933177911 16823661407168744995 5505035355744053900 2363239250005004410 16501699611983047895 13220107448799173955 4372396113765582925 118269236573102985 5909322508306847167 7324611978945401457 1403788961482546414 9819152578580490011 4406353962768169951 15048800478751622548 16325237109709786910 11243302213493208558 1212479254693716240 15875511859497024515 10884416222133796298 8894482310684026054 656093476259662376 5065920218150025315 15350377185680465848 8148737537938426022 14569377539880892077 8213627978205252964 12315871804810873090 6405765565701662074 6399573766324317001 15101646940611829270 74630798955077436 15352311413975565573 2277706287289114727 5915169351235403514 15380010613542374142 12986575637619952327 4046218770120081796 11158917419470989214 15209256685542827078 16458357653730965613 17766812006991448852 5303549467140934085 7522741421965101920 15527625729119723867 5376411163660287377 13584412115983437826 3965831890448754203 16545221644848698048 11097169704922590797 670965891257959554 649495389353250121 17085686774647024736 15424820524907216304 9532025440382123166 6858129006441134298 2340376968139852567 17976086561353553770 18299149811607281780 12915963151937851274 4309986077178689297 16644976341651051353 9317370489217394403 12051221754191582855 4661984771575684149 12306510844865907871 17248218442761381489 16432281504276715457 14979422662799291264 10127546477827546499 7759900873651750482 13042232719658029527 14841592878231596254 6733683573457317297 16931722163865744838 4266538857311914887 18117487534800882249 18408438893913726447 9591914200592603269 7242840055795544961 9380222949041256471 13326402001483542455 14460265892811299328 1407747407942169116 13129482093336327288 9569060151842547200 10383179575055141138 10627973115741198464 9312036843502237610 11191071142290931075 6692517645187507044 5143358669191607823 13986211807330913322 11557832024253939578 17473067149234619803 2133250343461023996 13259084862640560126 8595176329832966293 13555324449642022310 17306223248512454742 8003991805193166262 3028580249260992386 5785737022041148384 17343398732272137614 851551570393236525 17637863912466324586 8672768444952803164 316505396770668817 9295190469696626865 13703789801943738580 6821504284619731690 9334628157807191081 15384830478969581352 8551905825688910740 7903921297780259997 7186010548208134071 8662054211503716726 5512918641631331107 394269517384018706 3359647109878216156 18068511095490720213 5878909464722048970 483620651383561397 4805858875212643887 3090163068860631157 12805828633313916972 10219283933649739362 18422273972282698164 2205557527920015280 17658214712957849316 9548361105210187371 11287511286746320382 17575956037936041930 11125903217683961175 3961174769709084308 3914909133822711253 6371753452981599508 14996135360857225936 15956769781690158633 12911483910522551099 16063552383087119360 9943910371703678163 8046015533706306294 8557220422892882380 10117882600911701922 10466467694398325253 9515341874172144092 14069436034671134837 7850163187542587553 6349814868403291077 9953354328506124372 14471399788872844552 5709127881376665933 13057242378321327722 4799762298160209783 6999123489791722612 11404717487746543821 16472196472716651187 10806416632658644423 16264742202757828077 11597957922995583304 6183642784776232106 2104907291125889927 17085321279273296122 8889968419706066936 8969582904941594073 17240083363318148034 4991343041672212823 8489400764183786944 7852777548188154329 5354373186171563714 12300083126716975705 9605285742991609457 12544323745795935957 16594509206465768166 2124858723125840866 14441719335275149407 11730107873617052045 7566579644197105830 18191082154026274718 12063513630829800376 2423619156666522381 7131730451550616970 7782025640604196914 4289971238124299676 10560050466551885327 10936594311611103892 14914657656141345746 15702625323208452317 17825594401544200281 10360147441627558687 3203264188143578349 11630291888601061168 7168633088289480102 3746822362152484289 7088473251021174557 16083609023587977180 18140022336514673913 7457841781513347774 2301784417947827476 12244498270564177718 2604372676754206779 217512679103131611 5004803082671183692 406195631062814509 7220541951311131364 3189796671080007718 5143518872217400144 2429660504895349802 14809987459546264008 6371967336611852165 3029557968789806889 8043904553801053780 12607361837789349214 895358223641047187 12020239078627492079 13120408222787595066 15126458833588792536 13298428141582757383 4215706977592678588 4261020009943949525 14491422969543624218 17653573194092617952 4663715256061695571 13786966982195985999 6944730585134448831 13646770969853421251 13986338884853623210 8418006741863480667 5454089103713526426 5590199982316511542 16269855579233130965 15480139547455567209 9985466359780130944 964663308690879266 2412261396219910918 18290134632938597071 7942627685152783763 14825083124812227719 3418279712379259686 5575952951118475346 12009851090439499542 1536110415492975319 17377879625598867050 8840535669630899175 14499200113584058661 14781575539213856483 8219016465458426028 8310513589995505571 9107353814124847505 3371971263265571133 6561990724506620348 10343040005074971228 9284172419189986439 7095299634775532778 14279178765401106694 17454782604227007234 4733312324000748681 17707394690558903049 1766970717103183796 2351019489689906687 14459698725909850560 9383243684296593065 259703743299788002 4920651539054699976 7604062122838954312 7562984150624834978 13968525708498195051 13128850951924530878 6936075191039303410 16161050705048560946 16021555583304503308 11702615392501769456 8471674263100892985 3119095930256943306 13283846598900282822 10792631344440894254 14254148036701094196 7169343894096661404 128506877656142135 1053274158234336122 12249236664968787522 1773021491799463526 7775503125664000981 14214385360028645868 15701024279984268358 13151574170523434288 14062527126093228567 256
next_genome_id: 10100
next_species_id: 23
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 8, 12], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[3, 5, 7], [3, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7400402173702786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5891630733326683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.036918405328076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8655562049773391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7367879084514115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3337237287868595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0216107956325435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.462835978197047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23176353839609543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9464357122129494, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0233068937734924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35492616177983344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.356561802581099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6300473429253435, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8248627397733896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.09407975803025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631552301265143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7815421205638109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.19200245054224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.37746181446667193, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.516135161051491, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0154603028067022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8060262478602043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4156276640212149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25907282049255564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5791723915768328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9156801880640209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9543630877898557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6037313621831115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.787206750408381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5810687724893042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.761693609011993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2945475075813682, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5621239314746689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5810687724893042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9417643347507336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.031109500199173, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1235863555838908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0207679456421448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.80086129313196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043197263142420006, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7289618303565488, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.614195852031901, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7089376838131884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7979455085327022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9500495456368565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.558685552428643, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5754238484022922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17335997540079218, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9553517796492067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5232439853134623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6147616816870108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.823313904565079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1428752239469127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4876324133325316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2776347512388335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0691516901941154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.314252749123554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43287763859846934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.527722449737146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5192636039854408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2296521943077192, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0853516106445666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13986805801157476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.422228220696868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1226100284000813, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8377372739065896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07502884623443218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.364245921847539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.618812491852208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.347742809725732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13446099396051997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9503817691883283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6373087950375254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.759068146795049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.422228220696868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0859240329349635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8886959171231628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7786807811236596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1259699395287166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.669280131876042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6094104434867382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5192636039854408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5810687724893042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6534805557275893, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2004911176459157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5754238484022922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9450766843949978, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6091642400260293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3661182418379318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9164165836402733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0066608921691031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.347888835963295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9725779227954323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2004911176459157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0841004574600133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.123605425547812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10028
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
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.319158013623332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9798896043413399, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08483271307590834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.443869813561891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6510284490330214, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6959184692242175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.22353762515606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8377372739065896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5462211841264524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.835863242201614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16937979299822675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8985134498204734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9867454491971313, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5192636039854408, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.711513456091136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29819908600760225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.938188186986677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5342174638614199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8805824520099108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.761693609011993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6393111106608278, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6447811118992968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1574860123811367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.685137912074476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8890189159402597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.912962864515009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6558393679725025, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.145473398345382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.372625640361952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.518015089856827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04722410264170379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0385288685499243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.4794620582961775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.253062729448954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4806166650161876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.210185967075756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6617645175362166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.688866304935695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8646100884960268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.135519222706241, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.253062729448954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6965189674877119, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.765965439019618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8675619104460799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9424144435113286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.764391399332425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6522141765939731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9359137202408689, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.4624655918410046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.997420529992673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6005427836247916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7279344179871721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.894932295527315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9178671687342224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.190865518122496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3111352485740717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4213771398219322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1149914881473455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2004911176459157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6938294745022526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.205417703479227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7815421205638109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.379370771858355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.555451889956468, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7109364165596854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.738517877921149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7398583229124469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8813603444813799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5288972468287162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1765509598949766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14955165472985932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0708809685487102, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2004911176459157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.860582213894221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0207679456421448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.123605425547812, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9450766843949978, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6588823629325469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.07595894797998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5780092806726889, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.684481180375556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3635836665606376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5774720660461363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0630280672670589, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0863678966170047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.610136533660887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2402639665577901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7073080416050561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3153792317499913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9207575867159858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7253109461593331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8501848017334788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7737434018645639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4213930128700696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.318057294663436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8860937487050196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.756235172626072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9633134093988405, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8935042106363045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5582410732047143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0207679456421448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9450766843949978, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7219522530077815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2502255094453274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0749432920506497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20843837775416008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.765965439019618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.527722449737146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.216937980792704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5754238484022922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.19200245054224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7897179593182477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631552301265143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16513924123260337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.504005923004107, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7369603047635995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.19200245054224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6746579536459062, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.673938154058175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.406823147143541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.71525886404225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.100524476650406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.645220676754265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9669269092332041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8377372739065896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1938061287455681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.006661747129463, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2460374054217498, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.253062729448954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37689870363871236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7547500776152387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.613272695126593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.19200245054224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2658273910316717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1783774455482159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631552301265143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5601412695650816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.669457383531931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7815421205638109, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.631435549989628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6091642400260293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3731506927555046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.422228220696868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.67266827371749, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.132990940253614, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7142253592701722, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2949684945301426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6888208860256035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.508231500716357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5834990684453771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3323411111894673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3928833880414466, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2794161835015374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.176589245556135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.762077609698739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0154603028067022, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4051072248291816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19411593986867495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.444966330537792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2267565996331862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.3794260987847595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9042642448194118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.799107172744951, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.966818610060792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.728063925560529, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0854274270704565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.65724597967447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9219000262442414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3424572620339026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7645845018369269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.761693609011993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7142253592701722, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9599202453615316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7095514824557265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.490713478184636, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5342174638614199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3585934552166288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9113785788084074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.519745647761732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.761693609011993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5352170761007651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.126136559158214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0971419648462308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.236474971502274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.678588716853662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0384805888298982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.527722449737146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.090748120936139, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.932680941318133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.451131123724766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5258562371721875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2634697297544752, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3592825057574622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6863438741556703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6202833739553486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.514109444871922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054799320895967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.465969475923802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9970674796315715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.765965439019618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8539960762204732, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6702661253577933, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7691519117245618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3936146929639486, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1377548978193541, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.593004580163863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9359609157512133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7009789411751133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8693803539710574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.858254555363851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24617472012509511, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37927281174150124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.268997618766417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3607944108229892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8326990920432622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13409991307470276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.436713394369496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.892963940115823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7142253592701722, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6477595822193642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4988805074857479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2865460624013187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22142841140391112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.453651743413023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31426309255734286, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.453528007858386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6091642400260293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8431279906937792, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2996128093494124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0166383535529344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.236455588900236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 7.422228220696868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3139282645097572, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6530974876378333, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0218530613208814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2929514031536912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5425365631750713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21540848115788813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 6.12409848326318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7138639271627207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.483376458248827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9950167726414382, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.995373888237738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4620564678831212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6385529946061577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 7.475931918276633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 6.596464036879598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.191443283195974, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2117195251942725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.784210238338894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4626239352598067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589694705628132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 5.338536814809529, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1679087849517233, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07194972636549157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18573468362303353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2921068617948401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7591508793195485, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5414175982308158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.763118681806743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.612144709069075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5877213435763586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5819283758041742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5819647922331312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.167661146253284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3201856043528637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9064465471115237, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6466977038144657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7245940892907843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7295790647884064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7449441446477125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8056860325191799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9088474855941134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1151280076007872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.612144709069075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44879102887557454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5877213435763586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2679158807999789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974933438943881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.352740208528297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3201856043528637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3467318867072857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4554233749967462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0140455094604435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40701847437580335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21756601716750879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.272876264269303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3564756233776682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5505228886838905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.530785500710139, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36796134236206346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6664938836845589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6069284355626936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8417663296413319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4005147158211186, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5877213435763586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.662532185652949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4046116133361015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.975819861042449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5748771148087939, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6505925024308041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974933438943881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33234313250247083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1151280076007872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26348452692518354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6466977038144657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3267909603139417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7037023357412713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4095194863034465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5414175982308158, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.612144709069075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9064465471115237, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6538289083818958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6466977038144657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4106522624665074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2921068617948401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974933438943881, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0242608206989392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8359113520733044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4784701738441608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8530913879346397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1151280076007872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7115610854128742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1118033321230284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9136014938138441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3725409895310094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9121120381082426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.734100847050259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8530913879346397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8359113520733044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8788925148869168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45645630150564387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.738537429090126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26348452692518354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5877213435763586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2679158807999789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.352740208528297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8603154664466388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3564756233776682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.37115664778172, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1079072049947665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0141337515641167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24993478814441128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2102503990383398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1529524320295981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.660246247238123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.188040378499052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4450209609194906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7929335305985916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0140455094604435, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20672035314873338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1095748319294558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6622139607898183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5820783395347267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9611817845852626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3564756233776682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4415147672759365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34866536542611526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04767628436196747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6943715287253718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9896047802026802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6639546309465231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11221728890826588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1151280076007872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3471982904556263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.562203324796778, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10007, 10010, 10011, 10012, 10013, 10014, 10017, 10023, 10024, 10025, 10026, 10027, 10030, 10031, 10033, 10035, 10039, 10040, 10041, 10043, 10045, 10047, 10048, 10049, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10062, 10063, 10064, 10065, 10068, 10070, 10077, 10078, 10079, 10080, 10082, 10084, 10085, 10086, 10090, 10091, 10092, 10093, 10094, 10096, 10097]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3906711167280843, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3792638877363017, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1111946502547732, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.42601015246742646, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6698653191013199, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5471349871858866, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.35101534371915855, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9647462817148297, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 6.567715024859407, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2033247341907822, enabled: true}
  - id: 20
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [10006, 10008, 10021, 10036, 10042, 10083, 10087, 10088, 10089, 10095, 10098, 10099]
    representative:
      id: 9986
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.16707801622022475, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7284797323917924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.014206880530218013, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6466522026152464, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.46343005657056, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5635356290752407, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.9681834285448392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.007211596389618, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4931119684717347, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.21343974818258826, enabled: true}
  - id: 22
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10009, 10015, 10016, 10018, 10019, 10020, 10022, 10028, 10029, 10032, 10034, 10037, 10038, 10044, 10046, 10050, 10051, 10052, 10057, 10061, 10066, 10067, 10069, 10071, 10072, 10073, 10074, 10075, 10076, 10081]
    representative:
      id: 10009
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2161280177303206, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9139186158737935, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.031109500199173, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1235863555838908, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4564422763155916, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.016574448004673, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 8, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0207679456421448, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 5.80086129313196, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3134888201285988, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8007854392670916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03327521992851157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9198064776940372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41782117212664743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2763101265941177, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08189786907414803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3275473745904218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3218274457778627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5457063801274121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9996542860625119, enabled: true}
history:
  - [0, 0.27145863207883225, 0.00271458632093465, 0.02700979286124393, 0, 39, 1, 6, 10, 0]
  - [1, 0.27145863207883225, 0.0027145881279430108, 0.027009792679638846, 0, 100, 1, 6, 10, 0]
  - [2, 0.3299810173595665, 0.00904115595185293, 0.04990460147322846, 0, 230, 1, 6, 10, 0]
  - [3, 0.3299810173595665, 0.0073548054173307245, 0.046692294493971095, 0, 300, 1, 6, 10, 0]
  - [4, 2.8167568939480865, 0.031602297181718836, 0.281838893640709, 0, 436, 1, 6, 10, 0]
  - [5, 2.8167568939480865, 0.07370294714759952, 0.41674055778821734, 0, 500, 1, 6, 10, 0]
  - [6, 2.8167568939480865, 0.05635369063950169, 0.3943433559567451, 0, 600, 1, 6, 10, 0]
  - [7, 2.8167568939480865, 0.028167590449263324, 0.2802637701244461, 0, 700, 1, 6, 10, 0]
  - [8, 2.8167568939480865, 0.06752558940742939, 0.403202169365072, 0, 800, 2, 6, 10, 0]
  - [9, 5.653785863282805, 0.1426275433343013, 0.7391343555952694, 0, 985, 2, 6, 10, 0]
  - [10, 5.893154065116305, 0.13501372411093818, 0.8176783737363245, 0, 1028, 1, 6, 10, 0]
  - [11, 5.893154065116305, 0.18071090516283944, 0.8387925393583032, 0, 1100, 1, 6, 10, 0]
  - [12, 5.893154065116305, 0.20251271836381626, 0.7514900018791743, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.2017897792080941, 1.1669266488018852, 0, 1397, 1, 6, 10, 0]
  - [14, 10, 0.24463478215228862, 1.2765688676273796, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.15711134485868647, 1.038544481947121, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.18974215031667124, 1.190714998051949, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.1622331401890281, 1.0243481784873394, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.18942738420959265, 1.1571433083141378, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.4058622295106487, 1.623463583791866, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.27876420838753424, 1.1426890531745442, 0, 2000, 2, 6, 10, 0]
  - [21, 10, 0.5427525031952257, 1.744048428569957, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5766428598441089, 1.7113926272712099, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 0.8174228255501376, 1.8539349869951303, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.8302432290204442, 2.147667526618205, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.7111792300181426, 2.026632143038111, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.558992349005745, 1.6096755790869437, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 0.3884959403185693, 1.5463680565394298, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.5575125470152456, 1.6932146382056235, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.7442988083652263, 2.0562175363198967, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.7473231044641786, 2.131314581266059, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 1.1016685103492458, 2.786255907007537, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.6237748727864956, 2.0322381782548837, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 0.30459966192476473, 1.3803098467160726, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.29249305695532035, 1.2750050691534605, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.39349809750148723, 1.6596367990014553, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 0.6657317546198394, 2.1260164776538257, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 0.7709112163332832, 2.419300696588911, 0, 3700, 2, 6, 10, 0]
  - [38, 10, 0.7282876314241412, 2.051490528997393, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 1.7045974990301267, 3.0487963596021994, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.1513609274193832, 2.6323813882275378, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.463045122223078, 2.9706447961990525, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.57210987552851, 2.983251886821398, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.5222253236935461, 3.0536041334201984, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.7242149829994629, 3.226278703291524, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.113561092009137, 2.4614127784521287, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 0.8598826976931069, 2.3836030613188144, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.6074840212086219, 3.086237017184855, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.1502111804116877, 2.711314668185244, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.3060919215396103, 2.707204939116823, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 0.8234515578398063, 2.2773269324703924, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 0.7671325535331671, 2.0593687028228187, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 0.5895361177458797, 1.8458297066614515, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 0.5063878724081889, 1.7763987105546162, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.051114787559266, 2.5092824465590007, 0, 5400, 1, 6, 10, 0]
  - [55, 10, 0.8735209071409487, 2.1985390231315836, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.2537333404649016, 2.7432568717961847, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.0647946409474738, 2.533352064587496, 0, 5700, 2, 6, 10, 0]
  - [58, 10, 1.317586342302318, 2.7965475688755093, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.1238140256302054, 2.57062914109482, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.465980341138806, 2.831322655484026, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 2.6842741020075884, 3.894949271984629, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 1.8439572951321057, 3.2017818082275395, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.6426958878160882, 3.082475267028758, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 1.4376067591934298, 2.953306929533505, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.6123528086380852, 3.1809760568957106, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 1.6249316654174937, 2.981985610648725, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.6036283041005097, 2.859276986665262, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.6346524146063282, 3.07943100030497, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 1.3716743721447877, 2.986185137489959, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.4528707625921413, 2.8116423991679094, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.5182710182675174, 2.8726625186737635, 0, 7100, 2, 6, 10, 0]
  - [72, 10, 1.8202969317962279, 2.9957712925491853, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 1.5468850168862571, 3.043257713279662, 0, 7300, 3, 6, 10, 0]
  - [74, 10, 1.0094629803300765, 2.480814719460891, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 1.0990744950320162, 2.15463065213868, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.5692107130853765, 3.2083679585672877, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 1.7453353909685057, 3.1728079316875952, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 1.8738573718449105, 3.1974160587628067, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 2.3023501229822463, 3.614354261942999, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 2.474506553757274, 3.7189118993297803, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.2629440423460268, 2.6072654613028448, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 1.5933876896252728, 3.191879237869379, 0, 8200, 2, 6, 10.01, 0.01]
  - [83, 10, 1.6943787581978045, 3.335885573365558, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 2.188552254123423, 3.4451560268873824, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.1652010904983796, 3.6278022993283345, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 1.7141513693425574, 3.0892404671393257, 0, 8600, 3, 6, 10, 0]
  - [87, 10, 2.1141373011967257, 3.398713311332792, 0, 8700, 3, 6, 10, 0]
  - [88, 10, 1.6931682488550663, 3.422076528249441, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.9683217420179488, 3.430385889863565, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 2.3292401097431084, 3.7246445127941357, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 1.931789859621412, 3.419910694898702, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 2.4588034066198987, 3.8363729222742946, 0, 9200, 2, 6, 10, 0]
  - [93, 10, 1.9547806683147795, 3.372966693950806, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 1.727695908596733, 3.2916412605949317, 0, 9400, 2, 6, 10, 0]
  - [95, 10, 2.049918063705423, 3.4041955307658753, 0, 9500, 2, 6, 10, 0]
  - [96, 10, 1.8221408287775296, 3.397651402244592, 0, 9600, 3, 6, 10, 0]
  - [97, 10, 2.1776746677314502, 3.4137073401077225, 0, 9700, 2, 6, 10, 0]
  - [98, 10, 2.417522882424897, 3.83469201279099, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 2.1976804411947466, 3.4853997047414182, 0, 9900, 2, 6, 10, 0]
# checksum fnv1a64 697644ea7c1176dc
