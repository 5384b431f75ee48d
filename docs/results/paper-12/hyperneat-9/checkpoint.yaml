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

rng: 9392967569511718964 10174368717202131089 16458299204713990343 16776622023453034097 1754852277541203074 5099824563779433995 2112894343176503930 18350032021616611610 16409117740491896519 6060769570586677533 10713882636977682096 6816567068799548572 12020208124755118477 8745513791694116521 7698665903558706922 13761788341088401001 10224102685564773223 17080164982653717152 4737584426695772157 13425394069625422261 10206646064693849957 16629105819412049424 9654256567582414048 17752823190958001150 7087111447985373023 115881505369035300 2462350246183696655 2846867141867630071 13199941322914399507 15477647873767999132 6952002379461102200 12092867119374454008 3730298542354707777 2736893937152017289 6801762379074833697 18036208837558976851 15767596793342713945 6562109959643855478 14217026475339950023 14540227104937994280 735719758909905768 17873766178795259903 18041572723807258907 3365047660299174399 13323279626413164913 12550438063068902783 5127912620432157101 12035997439039517315 2009362464165293317 12322747328864751641 6384331515103538385 2080590507804788661 16460795599272586494 3245779663424434153 15402307586805316988 11050610164072750011 11211840575062294956 53431547409250450 15650733303620278075 2099679048163307424 11092090596799897006 12243930784785635074 18006477304836292066 4080656027780760681 10389811898384217804 4288805165212025532 9547745189149183428 12097767724911646755 5089657973846110204 12296572579364464743 17171332590495732623 9534627643699829441 6744601018089020212 1669048067411454380 4638867984853382693 17728067261669062738 6347699183372319112 6406463524233545819 16684099146199231701 16502122097681037214 13608007042992931163 7749269166731431970 5914359854242633256 14790403338307119697 17806326478062006828 17623935075437345218 12442789055388779166 1002989037789796027 720067919442345440 7332442642438552823 1647420093421093031 15785405542166968900 5775881123059941340 15275820116541415129 9490944876505047840 15470727959904424578 6237392232941706797 4614228203137760557 6042940125637529865 11670649614932849293 3956612609250468931 8148901648911343170 16037686571342211410 15607980692214817644 10693977659040237587 261378882628379453 5926082054283266781 9500780088384050012 8170556990696700377 11658519634607488101 13969726787960823924 14185078761764672752 2546221677172513140 18309928620839566906 10002631548532467230 6027754870481654654 3972757605178667652 13296020445659600193 9454357364692851642 1829319260148342401 17955505195382500440 15286583060940924409 5444535858416624546 3442543976211483976 3153049413666606316 4473552527711979972 4226161642688835710 8770523671552990332 6978670871000787994 5434208927618252732 5866817889865796167 2256834900745912976 17817040675418760052 3843217827614849552 6453673007577289739 5535158819875206957 13901666411053867734 6083740596050663535 8142456879058474881 9546291050212036686 13566047033819182990 10568226674584216254 14266547415366769061 1705306159355886656 5412860133824093010 11430961602860257444 403091124430821019 2278650100216058385 10365778610849837186 10577238022637571548 9384807964543732871 15068221628611477276 5495674370956009050 519672079952142927 16444175715857294432 9240181982501785664 12007194322236072698 9819137479328661469 9203234721074276245 17789461598010967423 14047376516828698790 11333141211852848699 10667279627017281646 14440367556352994997 17862832156322838498 16992508837426635926 14904707525331323310 15923054181255003856 12990091064878363669 14592326759185722422 2213584366526702746 16917235805223533161 2332776917161826420 16752198674485459959 10426452016132798607 14302282581221255487 7728185036589916985 10034010124688828756 17353001362820754464 562990454400164299 11293138032816491115 9731522549614824666 15763157466508269292 4203222613703229389 15681804293256281176 5810118893404659736 11295881794009080518 2954898011399019177 15373443075866933178 7973481210404646520 4711987962283476044 87814591716361807 3637334569256019274 14586937001488530016 10995897146721751930 14349142058685939413 7200548676280006989 11154670577357056144 12236722327018378100 3862574581349748371 13052172356384065374 1651311745067573691 14311524446357278095 8099719700036680983 14443218411290587551 2171286130694996659 17727542583088196100 11649929630065375221 10348630571907750719 7040663748048861358 16067398735580597744 7227342988301679674 501899110040300915 3717114828011316518 13329824669889112911 14908355850403271825 3999261437109286278 3110290616394535055 15841041080436054609 4959958017053330593 2654058172847585691 6114866700246486920 10616910840081351732 4244473427632597091 3289009811971550156 18015169970423832309 15051307018230031295 3922481939932428327 17370904199197700908 1463721754939371662 6005816140116481921 2067840410828602322 14244957882067220475 5323328311520788641 12739373906664573063 14952772610200611823 13640963709409888293 12918942468777232506 3443411457406921680 7429735811143146797 16334333461200319266 14541952887575543103 10461240469097083699 17545606668344733749 6955024429644110181 12771004410011884253 12624189616089078597 13904053515648033428 17263571587193082469 14129689217882518644 11127958924280113956 6418163411042264344 14537962630631589794 3319720484000061352 17749663971234763361 1184584081475388969 14094296546978971060 5346945794073970075 2731412582657620922 6574246035635759206 866459651733527736 5990161265432864977 12264078406923549017 11145106096651149677 13458962306873334501 5202420836503696879 9847592025990790206 14129608899334830060 2321579166732654561 5723394056580591564 4392799721970874894 7846331582756186162 7635403873341068178 7344776937550425779 6982084416760750958 15832536688104288771 8678052680983347092 2248065147583459311 14939756907219790658 5978725994905946976 6043655100321035132 11360163445995814078 9500335794199145695 15929529055812015460 17455636199901624473 12480089003788781874 18205413070895690243 14066573088340472418 14505109462473826482 16424065928737690605 15651051660452581157 17042109673683439070 1872183841969488325 13836709667366438454 7231403967258624892 2343520839519986111 16119345402407066471 14827001824781274356 15399778178362810090 849280496952181544 15168613360667316461 5643488790348499401 16999554007474609602 5822604508716806309 1974313883914477276 12366782380354846617 12183005997791211285 4185708102580422832 10390768968127709338 17395834473818124378 17543898739869280422 10620951114511188058 69
next_genome_id: 10100
next_species_id: 51
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 11, 18], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 12, 20], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[0, 5, 10], [0, 6, 9], [1, 5, 11], [1, 6, 8], [3, 5, 12], [3, 6, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.033917053137123676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20082259289779758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3923963141687107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.072058016867904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.131820819717383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.264285322913691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.505492569317961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3694508994852348, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24522176554061614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2516051148768155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9170244720856211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7027940446249323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5592150194218415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1191999227350864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5195991983380783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2895886037975526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45806388738378345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371840533329259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.790977704083998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7904144381223683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1659149896003353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.236506823251254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15102396797681228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5822625729209243, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7127860040020626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5697624107995629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20082259289779758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9120672910120673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724878150327532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.264285322913691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3694508994852348, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7030146158095946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04718559712255932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.471111972407163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1191999227350864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2649454703312655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855309089906716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6980223203386784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3598980519938276, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45806388738378345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371840533329259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.790977704083998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5968170598761744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2957956739335232, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1659149896003353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8408470891110653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7855080101863051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3086515924491064, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16916364950750973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6199129793271498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1616019892826812, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0511418856122052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.596743991252267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855309089906716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45806388738378345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7705377712123076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8140164006844727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2948705269769152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.596743991252267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855309089906716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45806388738378345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6721786482103719, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.790977704083998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8542438722676882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23104207042297487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33782222141494017, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0662050664198445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.879208521578656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371840533329259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.248322205738662, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8968089638068786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2036254538187632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19716478266182824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.891275256287846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.345937004233975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5420736866479113, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.033917053137123676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20082259289779758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9594090192597636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.600806841590645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.131820819717383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.596743991252267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.264285322913691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.505492569317961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.159041659894101, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30643378616852307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371840533329259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.389809040766104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8968089638068786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4434768932007396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1930016229849786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.891275256287846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6980223203386784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3598980519938276, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.081138537613684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10371840533329259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.823248450580411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5666661977240641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11859435472884794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.891275256287846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.789646441211038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3598980519938276, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.033917053137123676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37496997621757167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9594090192597636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.131820819717383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.596743991252267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.855309089906716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.505492569317961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.081138537613684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9590372773228972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9594090192597636, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.070169112880114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0932765732804903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3904630529827069, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11524699791345894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.237250221172676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.033917053137123676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20082259289779758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.290737028562523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8968089638068786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2622420505964023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4022002622370334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.625488542267348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5273761006429081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3694508994852348, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.548685173324233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8040365096859606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3993637088480084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2010437697891048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0900354612202285, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8216953765564898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6773525902470285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29123855486825323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.707685715679437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8352947184136045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.6841976917150547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7489345441850672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8040365096859606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3286200993561383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.661743344459812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2537219989633552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3751407090656931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.389575761721531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.97147614285849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2010437697891048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7237171706197738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3353525752210775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.852202213605974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1312825082263101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3853778443556455, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9724903760995877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07987068178266715, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7325377909784622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.108816261280051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5772313787289578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.208009742900634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.168617980307671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.576346306928603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9521084213403902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.186131007226232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8040365096859606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0743639240669634, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0296848450747473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.29570731912262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2010437697891048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7671996573581564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8744854878767563, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.734599383609018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4709874674249075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5322388659561708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2059143323345869, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4045547540547452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8815612422924086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9814691505532611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.5786545386775788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8808762573302562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3602879572980364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8040365096859606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8901434573445195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.135623036208301, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2089245586640223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3811368611427084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8677159149133526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.8513871989045576, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6116627841656389, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004352404924978348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1471113721154276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3649676346817055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31638129066611465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3982630843768926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.872028662747044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.865535452600886, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4897812202012226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12429523454472102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.397095497748861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.20219355384427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1393865847055352, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23653692139717059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.0518425363847985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753441107239035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9298033452903778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1393865847055352, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1872908399695944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.254137409417687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.002785238265405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8032895898759755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6913221160879488, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2508181919930499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08893391456020412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753441107239035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5258929410003939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6359339136372084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.054006884401023816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.002785238265405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17305242910314567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21550784117691152, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08893391456020412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2710624402821932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.0518425363847985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.186604075254951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12429523454472102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4897812202012226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.054006884401023816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6820939341195926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.20219355384427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19634769471909086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.002785238265405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.443501200804279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5150980189662863, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.0518425363847985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753441107239035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.495882657361173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4359025138337325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.397095497748861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.20219355384427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1393865847055352, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.054006884401023816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.691722698056925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753441107239035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5728903357206294, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.675667086334162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.054006884401023816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3291494277638145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.397095497748861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4742312704842513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41386943329867343, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.237831587972853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5829860872488772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.397095497748861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.20219355384427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2408792464291838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09592871496310137, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.188151956465834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08893391456020412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02510068005056927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.375607409420325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9753441107239035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8357294338740753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05663486544237961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0756834733449594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47468016536858015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.01788184669783055, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3773493303659092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0473791852885088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.589359471582309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.04223580192446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10788970037926804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5992994791575756, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10885406844587703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5492644446990962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.589359471582309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.436234853640125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5530800953681021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.04223580192446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7206001379317525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01825183969786548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9922554711186269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.781466216540994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.04223580192446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5822518926653383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.340322227882914, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06975265300777389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2948022000570164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8129309720836337, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3550944190473029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2819809819318522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.541083171802818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.534642277670969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6012370877076076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9906100345197166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.703737138561202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.011450453379100556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6402640361336512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.518787661115619, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.723561503926964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0473791852885088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7902299852333295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.21635984962664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.029376555251017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8510468184951865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0473791852885088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.589359471582309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.4068666968475805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8180025997943826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.799548027680545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8103053633219157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6313735139977845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.051495051096974, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1151127694534178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.5195008794519924, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.090788405273576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356378885116633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.004977267350796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1003876750993227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.91292853980499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3984748757568448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.835780413662762, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.02735858155873061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.589359471582309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.04223580192446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1663358356891413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -4.058357930008592, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8713169981768905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0473791852885088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.589359471582309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.8519909562896535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.339592733042213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3582670774802035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7085518308363974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.793118027526198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5036096594851457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26672587995749764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.97683151028855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9462925504008008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23168865862589164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.501997106009362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7774561374868596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.265540152072985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6545029646319325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3657525177643621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6775913064992563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.263006420033675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04998530412300384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8247738921589198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22857282419762032, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26268098164634246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0996874649535826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.215569016765872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8208240536912985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38983915720036344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33147234477180676, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37671543555224574, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.363008409183782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.32772156131730745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5936484770461834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.268423496458467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9504441639424426, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.508093539339613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7698919717983834, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04156218138706702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9459799525364774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8659598351183868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3835709471582164, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.386236599237113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31098481948520496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.838047223057284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.846490927231369, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3693482883946524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7246616883975842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2560541121775133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08275734365300469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1664931449657635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.222117194188024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1934315130399724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07836537089420335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8617461370840613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6125951431362937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8921951736547755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1320213830940754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3529145928241372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.55725246703183, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.696429547122203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35737314575894885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.061082705767937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.090946880830722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6156885241904506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.903530674686772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14574270344202106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2410018796773907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.571729605263225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.958357936825054, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.730535071069922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3526386208749785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1759488070261185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0930510802828777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1685043104450274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3624575494926563, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5716764572431221, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5735013528185386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16887111771530056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.347908640329547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.257442933937052, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5061177455411283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3181189056565004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9082009071739732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.587723372158383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1245536232508273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4228047185161161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4724118798882504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5027198958981538, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5946438235098126, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9520116396811344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34438643164292726, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6479390865535892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.812644462681122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.419273103114875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.580224324252317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5679769173250193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24188354706251713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.142952188314619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.81327168544564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 6.101069699356043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.097493003966702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.100820246364096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19549713117565198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3316143591705053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.665587659694253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.301624261796275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6144110556177671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.267882188738149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7563246856411758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.2241045442730405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.510720820344416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0062666701360482024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.689062111901588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5940628948903575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.012551924955093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1446374499590193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.306468865435505, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5663349267309046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5155085770637358, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10002, 10003, 10004, 10005, 10008, 10009, 10011, 10012, 10015, 10035, 10036, 10038, 10040, 10043, 10046, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9910
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6235973062296154, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.37131319282613495, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.617658912102115, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7484061064933534, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.19716478266182824, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.789891709691938, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7855080101863051, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8073177744402762, enabled: true}
  - id: 39
    best_fitness: 10
    last_improved: 96
    created: 92
    members: [10000, 10013, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9973
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2337027429661698, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5882632673611667, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.449167067707893, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.83216543192933, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.9511659745479832, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.269956414079624, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5299356311435741, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.2160353672034687, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.9976995535068287, enabled: true}
  - id: 45
    best_fitness: 10
    last_improved: 99
    created: 97
    members: [10032, 10033, 10034, 10037, 10039, 10041, 10042, 10044, 10045]
    representative:
      id: 9900
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4897812202012226, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.15646104174950656, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.12429523454472102, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.397095497748861, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9960983220325914, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.8902678548756375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.20219355384427, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.709686248348465, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8822594310306214, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1393865847055352, enabled: true}
  - id: 49
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10006, 10007, 10014]
    representative:
      id: 10001
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.24522176554061614, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2516051148768155, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9170244720856211, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7027940446249323, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.5592150194218415, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1191999227350864, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5195991983380783, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2895886037975526, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.0038128973176952963, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8987287447916759, enabled: true}
  - id: 50
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010]
    representative:
      id: 10010
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2997443528617807, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.033917053137123676, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.20082259289779758, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9594090192597636, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.600806841590645, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.131820819717383, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.596743991252267, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.264285322913691, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.505492569317961, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.159041659894101, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 349
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.030762161145085676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45096011410309395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.655133025123126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19889190960365943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44318309441139453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04504419831711762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.690174165551168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17878818350142045, enabled: true}
history:
  - [0, 4.03820325508561, 0.06641180857233181, 0.4459285032639543, 0, 79, 1, 6, 10, 0]
  - [1, 6.980281987620666, 0.26244974005082694, 0.9745779111387508, 0, 146, 1, 6, 10, 0]
  - [2, 9.997941673956857, 0.7858012755487945, 1.8000610267660444, 0, 204, 1, 6, 10.01, 0.01]
  - [3, 10, 1.3824224796136675, 2.141578510847808, 0, 349, 1, 6, 10, 0]
  - [4, 10, 1.518142788313505, 2.5506738620469402, 0, 400, 1, 6, 10, 0]
  - [5, 10, 2.1878531048528784, 2.656463724013627, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.696367751738971, 2.4475075221436757, 0, 600, 1, 6, 10, 0]
  - [7, 10, 2.3587440443491583, 3.014074009254569, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.275315591664287, 2.9494012999232924, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.448271958179522, 2.154746274893172, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.0094300519091393, 2.7704048861115496, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.1590276896122247, 2.7560167836270812, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 1.9741648783985495, 2.64229122227312, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.9037973550065959, 2.575845503442597, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 2.2606613543030414, 2.9789942780889764, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 2.0504242839451248, 2.801434276152713, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.5549221425657915, 3.294701235227033, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.437997094627256, 3.0753412200543377, 0, 1700, 2, 6, 10.01, 0.01]
  - [18, 10, 1.9530482296875546, 2.910676870323644, 0, 1800, 1, 6, 10.01, 0.01]
  - [19, 10, 1.978813459833964, 2.627235672703539, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.969980442667765, 2.685687035214847, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 1.8935890239213973, 2.4141579286740047, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.142130481777363, 2.7673429140507295, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.52893630217675, 2.832036679109539, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 2.0000199522576683, 2.728957184596724, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 2.202471581018999, 2.465760823650189, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 2.292997540712097, 2.7692119749875483, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 2.3817855281050124, 2.97952978148312, 0, 2700, 3, 6, 10, 0]
  - [28, 10, 2.753935648491467, 3.147889378977323, 0, 2800, 2, 6, 10, 0]
  - [29, 10, 2.854003348779423, 2.916705850523151, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 3.940547895809848, 3.751707227444755, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 3.171718345884324, 3.331419687310084, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.7765801343030403, 3.2682291705702813, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.6672488767724456, 3.3134953575354107, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5173470234922477, 2.8446727139057653, 0, 3400, 3, 6, 10, 0]
  - [35, 10, 2.163215560432267, 2.8729948767481077, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 1.4483608171054874, 2.4164294356640568, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.4957811977946163, 3.1494797873979734, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.7952985806967505, 3.116341930252949, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.4613100353741784, 2.4721140559702643, 0, 3900, 3, 6, 10, 0]
  - [40, 10, 2.3699761165106605, 2.7255116796095495, 0, 4000, 4, 6, 10, 0]
  - [41, 10, 2.7306533807421784, 2.873298361829993, 0, 4100, 3, 6, 10, 0]
  - [42, 10, 3.0041694258346383, 3.142071020058758, 0, 4200, 4, 6, 10, 0]
  - [43, 10, 3.1455719107972384, 3.104063103317334, 0, 4300, 4, 6, 10, 0]
  - [44, 10, 2.906144705490241, 2.924982795122958, 0, 4400, 4, 6, 10, 0]
  - [45, 10, 2.983615334623081, 2.8878554145673685, 0, 4500, 6, 6, 10, 0]
  - [46, 10, 2.748997407773648, 2.9322653384141213, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 2.6231569046259655, 2.8636596959588836, 0, 4700, 3, 6, 10, 0]
  - [48, 10, 2.773473522049276, 3.0213237502090795, 0, 4800, 4, 6, 10, 0]
  - [49, 10, 2.2386360612025897, 2.7327615369576534, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 2.244477378375324, 2.5075110256241393, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.684126501050735, 2.924136332526252, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.5691633399819898, 2.7039584450190577, 0, 5200, 2, 6, 10, 0]
  - [53, 10, 2.782052287115619, 2.7414904028895135, 0, 5300, 2, 6, 10, 0]
  - [54, 10, 2.304824043003036, 2.5163111596354932, 0, 5400, 2, 6, 10, 0]
  - [55, 10, 2.65213900365104, 2.641153863740637, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 2.8076744441174712, 2.987757331104254, 0, 5600, 2, 6, 10, 0]
  - [57, 10, 2.8812492357452184, 3.1553226670142545, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 3.1650009860607935, 3.404158181369656, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 3.417301676442126, 3.5901286749825, 0, 5900, 2, 6, 10, 0]
  - [60, 10, 3.1807124590257554, 3.2071158549792687, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 3.2323962698584023, 3.3608515220528594, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 2.694599757240602, 2.8794133817484973, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 3.093873051155774, 3.2931007661807374, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 2.415132272621733, 2.725381717748453, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.5851273038318805, 2.905566138331868, 0, 6500, 4, 6, 10, 0]
  - [66, 10, 3.3668527405059474, 2.9954282611679544, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.756575432337552, 3.0876027449959533, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 2.774217141817073, 3.0580704226974036, 0, 6800, 4, 6, 10.01, 0.01]
  - [69, 10, 2.8723063759008114, 3.176768933030715, 0, 6900, 5, 6, 10, 0]
  - [70, 10, 3.2162721414590174, 3.392709323552766, 0, 7000, 3, 6, 10, 0]
  - [71, 10, 2.7183592428646968, 3.5874635250497886, 0, 7100, 4, 6, 10, 0]
  - [72, 10, 2.953692375951984, 3.637332198536849, 0, 7200, 4, 6, 10.01, 0.01]
  - [73, 10, 3.170960401430578, 3.4484069991267963, 0, 7300, 5, 6, 10, 0]
  - [74, 10, 3.1946801924999546, 3.5215759146191363, 0, 7400, 5, 6, 10, 0]
  - [75, 10, 2.537763132957013, 3.172567940631414, 0, 7500, 4, 6, 10, 0]
  - [76, 10, 3.4539928714556396, 3.6175868743913253, 0, 7600, 3, 6, 10, 0]
  - [77, 10, 3.0957179108321196, 3.6672697222723296, 0, 7700, 4, 6, 10, 0]
  - [78, 10, 3.402077857054536, 3.6302128066569703, 0, 7800, 5, 6, 10, 0]
  - [79, 10, 2.77157276497827, 3.587543084227197, 0, 7900, 3, 6, 10, 0]
  - [80, 10, 3.492823875401777, 3.7814332957839887, 0, 8000, 4, 6, 10, 0]
  - [81, 10, 3.8383454697942256, 4.0018178848677515, 0, 8100, 3, 6, 10, 0]
  - [82, 10, 3.360085767098852, 3.9843335925914154, 0, 8200, 4, 6, 10, 0]
  - [83, 10, 3.0194468628558, 3.7742489234948753, 0, 8300, 5, 6, 10, 0]
  - [84, 10, 2.0447842583108904, 3.0955487208464367, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.983007675551411, 3.55004704074546, 0, 8500, 4, 6, 10, 0]
  - [86, 10, 2.891848330648116, 3.6380171048483048, 0, 8600, 4, 6, 10, 0]
  - [87, 10, 3.1606293703480817, 3.2791115823038193, 0, 8700, 4, 6, 10, 0]
  - [88, 10, 3.5690735299618144, 3.804721413280114, 0, 8800, 5, 6, 10, 0]
  - [89, 10, 3.0286890376802176, 3.4390908401633578, 0, 8900, 4, 6, 10, 0]
  - [90, 10, 3.6983994589649614, 3.9034318640779797, 0, 9000, 4, 6, 10, 0]
  - [91, 10, 2.68987354521952, 3.1689619860525973, 0, 9100, 4, 6, 10, 0]
  - [92, 10, 3.2739986106247896, 3.4471466044168397, 0, 9200, 6, 6, 10, 0]
  - [93, 10, 3.8893763811457274, 3.615799109408573, 0, 9300, 5, 6, 10, 0]
  - [94, 10, 3.76286747129775, 3.4619528558944395, 0, 9400, 5, 6, 10, 0]
  - [95, 10, 3.3124489168438, 3.4114281344035677, 0, 9500, 6, 6, 10, 0]
  - [96, 10, 2.977482040039253, 3.5458315793591817, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 3.0987343989719194, 3.2990353422630836, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 3.5409742456395343, 3.7370138641054425, 0, 9800, 7, 6, 10, 0]
  - [99, 10, 2.877140626127737, 3.2353985328001476, 0, 9900, 5, 6, 10, 0]
# checksum 9f2802e4239daae9
