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

rng: 17791419396143353355 15752001243948305030 7912103419908237761 1529533657880837013 14329601980013977259 6719867550892474383 13998107329962845510 12293038807977338505 9124225307447497832 6681260582053497165 4859933245958483168 16235362323494333799 6454311055768676069 8013313678677202973 12011020610336312616 13967015973263591263 5910718969671270273 13958865364751397874 8074314472153504035 3812621959190986638 13934380130774127972 5301036116990987680 17392741586210284401 16291890738565787868 1626173665755871079 14245287954307489268 12912110746076477856 4980271838056218834 7337696082013847909 17302563112438470720 16648396044952721771 2537135443932054951 13613503543026783873 17614270035651226770 4987325899269655369 13829860333307853513 6203842020945321003 3137211905002340589 14747092342579531553 6706157089630137809 5259895781703765962 13111739460411909345 14496588060023086842 4830998004069826414 4274332884284617045 166751893694769318 7213334733213561458 8277354433401240413 12333737113534535407 5153489506042664572 3449022581125593019 15210005798885875638 18121989416031815946 8756900501071714522 14512955519832824430 5372816677857697661 12552969778543777484 7997831768781396003 2947801348193544771 2029635321732571044 8032017961385889855 16932425922141327168 13944988515583286483 15837477713252172105 5646002567142317933 13624677976585210124 9749750259052660542 15814793861653541050 7273680576236037343 11676632262299574555 15541766308703479443 13093513796700606350 8660873840736855882 14017014776092176120 17687551025958513069 7248859059435001361 4613999344408801837 12939605086623420231 10678021214097710666 1386623951311181386 15281120630572786295 13393970073157521577 15099559334717616344 5025546209715987409 4164215974622799902 11186309363949486993 1489981715584414123 7069708742609229796 15000160825503672102 15778788584284467829 7078798453653435856 428232566831243121 2124335577720759240 16270745057057736012 7935048365194612604 3884960870809727021 3374607875353468247 13762705176387946860 16704246711828097769 14303495506581176071 13549970577575083390 3151110540183186613 12009365446093060873 6126773030510737834 8375368914606015731 13334676621622468357 4604844519826553706 987796351247176315 7126774082062289886 11981086589971144344 3892696182756367641 17138773792528096990 16530093374167765684 7193548570112352049 16573778622236154569 15707745239545967657 16624422842674279489 10377230796202007849 4469148415161178756 4831015703301960940 11516636673011677892 12535698750619247242 9853592538642695323 7326386367598712314 9219340435833193719 15376378045545354904 1418613164021804504 4477422761518325617 11652804237054716355 11124804080708351652 4473675253733734742 968915745662723101 11637891969461700490 14522572267729035110 5431628934174691815 4480099547178201517 17736075599010847571 10975960499050086296 13305965033257896304 5251537565016942396 12650716030282367723 7222321300816862698 8154763433488209845 4904773054426896817 13909367017206889233 17668228199707300720 1413634897962701448 11896816260697310514 5526380263188980616 8257978616025777013 13899497468366604066 9430208731945177560 5383538527379195240 5841781585465261019 18113404545455040002 18001898597978758669 10292197820760314544 16920101582353255589 7323941096823457787 14037389603703625105 14113656107169281945 12712159287615989859 14658355876676725380 16314498276199455329 15566934690298673204 12513027860404700386 6964268933723258261 6271025173617029274 8293581048429305852 5781271461890055458 11454740981292741837 8174445743109383169 12009877627022757558 12663137391401680379 12572947256801189732 8641029159666019342 13646859966267873114 9943767912600301946 14189130170441603464 8719082194986245262 15325176792154466635 12140138160766566002 13481990995257131054 6333490740552478862 11749314189877295362 6516353404944901113 2855586616482323450 1405047274498060111 9921637319243232146 12972028259478599547 8301386742264299881 13426769368702093419 8000244666910968003 12813162118064341635 10214103932677347090 2996789129689802676 12898316413510871243 8166561928549296599 588072395936838492 16657487125644074972 9196474785239691760 2903913396669429840 14233825529782177629 6130142252461900821 18177060427939337412 9234448929150571335 2964893377892912720 10480048714168390859 8947622103398668357 11823179742992885693 7242127803138975289 504098541701802881 12233915489111628198 14765373482290929850 13891863171949339480 2378535782483960989 18280413388819388092 866322402722784160 4200551909475427382 10593251252688501886 10383005712689804338 8061336702610583046 299314850826137659 14597947323827943166 304036232139581953 6261262782055226221 3677589908673632882 10252905068232037470 7832888132979706116 12179935003518529602 10911456873173630707 4964104094574895173 15504981141136877754 2459039652179463288 12832798656969017005 15461633404508257546 18350845803274946732 11862501640941207971 17691991414022584876 7533723288097986657 16621985707752513395 8800627344577418454 465472235041584088 6631635346000239783 3247701998309995868 11331959962610639890 9290568827668126062 16269404332752319234 14097722160989593433 10364017816325743496 18410419321507345952 5400514828645098202 16329602902781188439 12293583498243544654 12914939566584036563 8360178226737385279 16790588517730601647 16912320476421248491 769954095826214476 14078374502312592880 14441794794455999443 12473519064315417395 4092624781992290725 1913501045767085653 9068387037601070690 11697978403822826619 18334864774358693148 8976627764999518600 9905769486223790881 15231905443132721174 3159287524924524476 738739917848293659 546495825834573922 9887223960517457601 3660887079082634031 4615324409457586521 4619171745208250607 1761367527960656294 17406449586976832121 17133869217778467039 6831139255333851212 49831146876728475 5882441552031420574 776921551068499885 11433669016222067619 4350285930074627256 17161424258592263570 2962488787748011577 16650348864318207918 669976409292948611 4121071138907123432 17771565292363756292 4980108216900473007 10875916691000002885 2157542020541487112 8446558044776286818 8229926075072737630 3842148665522184032 8640220263424012285 1865846273006870835 873995125406494040 5679827183674192277 4175822598666324623 13556990689544824382 2956037525288089677 17650354365335519865 17600901398024380912 3829802640095255808 18445498142709126002 16271716273181383183 334357709712476564 5558154985894117601 112
next_genome_id: 10100
next_species_id: 61
threshold: 6
innovations:
  next_node: 14
  next_innovation: 29
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 11, 21], [1, 5, 1], [1, 6, 6], [1, 8, 20], [1, 12, 23], [2, 5, 2], [2, 6, 7], [2, 7, 28], [2, 8, 25], [2, 10, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 8, 14], [4, 5, 4], [4, 6, 9], [4, 9, 15], [7, 6, 11], [8, 5, 17], [8, 6, 13], [8, 13, 26], [9, 6, 16], [10, 6, 19], [11, 8, 22], [12, 5, 24], [13, 6, 27]]
  splits: [[0, 6, 8], [0, 8, 11], [1, 5, 12], [2, 6, 10], [3, 6, 7], [4, 6, 9], [8, 6, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.337381140199107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.573703208977318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30931457605168294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1139497516907304, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.1326492241668995, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2137691269715711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.3002913925129111, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2224707471290812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0803985527965877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1730204861215086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9534300632853594, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.01315972081068184, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2137691269715711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5789347510895383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8459672786461496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.5009291905421005, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5828533085058201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4809183970566506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1223482476048172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.400328346157237, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9574029739038505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.263941430181299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.421079005451242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6386414983995891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2779027157290395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8338885586296518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -1.122564923182581, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8904255599784141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.016627630606285998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2779027157290395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6297388177724899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.4906108028145635, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.288623506690935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.554260033351621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.3002913925129111, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33326548926439753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.9154760753259197, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.38451570237446564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5789347510895383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8913082275793904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5275874779129852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.51864415062762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.07667813253240452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.761960079434827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5454953266902225, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.1512882243773832, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8217085707983479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.827318443758971, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.6609257777390156, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8053062560177595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1835088562196554, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.538087755991526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11151516486381441, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.400328346157237, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.3444082494478315, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19252182384472621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.050097423028586, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.761960079434827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49551300169668555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.899852270396422, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.09882414598753728, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8459672786461496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.4618202646699885, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9046499588394155, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.5090840483298769, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.5280076819989175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8498461773059072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4942057520590212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08767727383721222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5828533085058201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.7448027932737472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.761960079434827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9835411982222447, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05981714934265786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.720259252468719, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.31916409257132494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.820915471861182, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.331376070152596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.507327255468827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30931457605168294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.8380028205728622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04694820343223782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.4197878352536, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.2753741557146242, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1139497516907304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23458076392708171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2085710680363977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.327400396943056, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.6439453073797792, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2224707471290812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11880379788211493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.310224100025322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1223482476048172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.8606216639352615, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.1822241961107487, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6674128774022026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3562686854850363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07803229992235752, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1139497516907304, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.615631684312041, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.400328346157237, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2224707471290812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4877110384487389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.050097423028586, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.761960079434827, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2671332304906606, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14210527734259434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6386414983995891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2779027157290395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.703049255643736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.28904995737362, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2155468139469936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0091969068331403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03540988674909251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.551508484621055, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.007107502317110548, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3296505621177458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2949360990438428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30931457605168294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -1.0422192805755481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3682564508465336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.759765303033454, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.6389625796893847, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9295125200331924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.263941430181299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6386414983995891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1794991393268378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8459672786461496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.4906108028145635, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.9631327743332865, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2224707471290812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23244404216021647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5828533085058201, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.111463938546665, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8724470186084501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.635832295798317, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9534300632853594, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.061991508506453186, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.667365766170794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26230758152034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2137691269715711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.911519485548357, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7032849497474614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.161006962767546, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.4642409513860932, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -6.574419718571612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.49719905902682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14685953297780177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5557076762069518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.0761996486896335, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.8955618704503303, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.556558080149059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.691202069034805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.263941430181299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2537074066644402, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: -0.6386414983995891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.76883531603278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.925489732696368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9046499588394155, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.9837657558584665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.011248184305651436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.015583420544591373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.078715096752686, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.6633875543009393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5789347510895383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4590892936819602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.4405748779283325, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.9046499588394155, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.4984056087703599, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.688872727844328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3633378135656367, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08476428879016579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1782384990792436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10734364694915144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.14787597827068677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.884015133548075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.2091735321988386, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.26348127234724394, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49545122157229193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7740170972839908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5080912134824573, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.579685089650096, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0118651929972895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.621530913515928, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9239106014704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.2836300546614026, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1344539677290723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7740170972839908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.394695735053864, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4392761074313505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.995176903633836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7149392902169793, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.579685089650096, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.03820988787191104, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3366302800581417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.456111761606358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3081868226400664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.715954638009982, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5559409618714437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5827249916036277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18077211429280138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1549308402304392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 2.2917989017280735, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6709193561231952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.474141455638529, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6834309748076204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.995176903633836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479828725032472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.180686645170023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.476606885252988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4392761074313505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.12191220847211637, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40959494449716805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49545122157229193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.056581855213362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.125799790504721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.096303645921101, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.579685089650096, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8238298218691755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479828725032472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5181809047694974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098488488130735, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.594839772359613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8616098151788509, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29374274862399985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3685728924740271, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.094536294567446, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.8729011490924784, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3566841065976567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5103975906047458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2496524336930452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.995176903633836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.8256373268462891, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0118651929972895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41155993313796824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.754597347527194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6567184170398845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10092014454589027, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.2070052674331526, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.5503898137412959, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.34118758210918143, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37012194920662866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.323572529597856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49545122157229193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7740170972839908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4258287475039633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6336762945329006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.677614640387577, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -3.1609256949200177, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.47822326742994214, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132029821975928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6709193561231952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5434252289933852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.318078978627878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.963751764155117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132029821975928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479828725032472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3821201283797535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.868573404444049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2496524336930452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1147308171103827, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.6639235659057382, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132029821975928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5479828725032472, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.147069262644955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6105909030092562, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7523623613735921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.523359383727066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2496524336930452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.715975577855873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7983066925435902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4647580110009564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.965934966518097, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4132029821975928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8776056165083661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.611375226975861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8498508917329686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2644007624659115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.214760537342043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7462489212626722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7556947858698464, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.501404252754469, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.7032439629340099, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.050804653989392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1483920396358152, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32042011671812687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1361427366470407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4954751672040314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.995176903633836, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.0236005498763325, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.579685089650096, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.5646522625065089, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3202873546807443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3157934370779003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9657655687965218, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49545122157229193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5281439398535728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8811870493369325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0557436985030986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5080912134824573, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.8990293695482408, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.9592653909896676, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.6923281910350277, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.8602988179611774, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.040319922261198016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7813853973288625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7740170972839908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.042649265616451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.831890535293588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4493574559246003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9423501596784085, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.210937640756534, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.04136109296297774, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.394348200926046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5559080857684622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2143815337019914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.327466822353781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6230033272881426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5948283437889006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1784332565299587, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 1.0251383705641963, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6998960485096946, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.5509858272115268, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9461133866395298, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.063214549508564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.982217916466048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.033177307683347645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8237284491651073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14176702403252617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5119666371107847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4054165754212762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4217728504910221, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.6918451534471761, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.9789021096736743, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.287422627954313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.651146905581427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9192728740048561, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.965234255517032, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6427971843201619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.2863498477731663, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.9159245367595965, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.755154666082416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5888215172080122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7865916749000936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13936427497440687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5799555221033468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.913885047193709, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.8728643611441824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3727156327819523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7916319572769255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.623362617588122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41060059588307884, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.9677679057760418, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.04298228222709022, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.2921133170095984, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.882483603025414, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7888594663498196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1624487118197888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9017632533112392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.49073936909654026, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4654743063041398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1324813795671034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.389512475932648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2659916733489179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7085885536703252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.9366044835891763, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.2921133170095984, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.882483603025414, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.736783763602189, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45135476899814764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41118016619772757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.087291182253706, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.1163175176650997, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.310588789018487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7262029851413282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34078313374401425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7100582205741155, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.48990886729172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5328935793245564, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.74262800839711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5248888062908788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5378909771248183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.872510907900288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5345360845352691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9123364311598534, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0559082088712084, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.755154666082416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6514220700171175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.515571104500232, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.49073936909654026, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.6691404538131305, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2799169497137473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5968257356310326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15050410415788873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1496623825200054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.133899048609296, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.9159245367595965, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1114154546067656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.651146905581427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.3977521652488054, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1114154546067656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.74193812731654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.29659723024180273, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.9159245367595965, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.74262800839711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7302622223018528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13578803626764174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5870360928800461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.15402522470363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 0.2519032218698398, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.9159245367595965, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.74262800839711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9017632533112392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3703081688551593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7862931016986896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.02834596504559228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9123364311598534, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.5988492668544407, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.297715716465323, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6122965749179801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2659916733489179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.469681364168665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15050410415788873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.5904397070917202, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.9972177833053724, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.4270795745841225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7546618110458798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7893825156179513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.537951627130862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.9123364311598534, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.843141812095644, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.7152085647916264, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.531622633062679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.487893122130774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2659916733489179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9748371063238914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9016573139329123, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.9677679057760418, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.8969700122238091, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.5988492668544407, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.755154666082416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.123952423796356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2737713817281944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5397369202588278, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20529461002141192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5621740752366127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.651146905581427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09529869650425504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2659916733489179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15050410415788873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7737003105728029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.327959458788769, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.267841503727722, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 1.2921133170095984, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.2131128694639837, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.755154666082416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.081237483292777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.039932317533685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9017632533112392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3199866726455187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1771826791035096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6783438720629433, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9334252334307842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0137873268743345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1302057746346668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.946530604285349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3423465285798636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.5654205608520444, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.3816162344991808, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.046443375828138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6235404734607939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.812771741785733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45109045610969245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.15829306121346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1188087463873635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.7646630805273302, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.4685986082295317, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 3.5042930810722672, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.4479216870430087, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8884135224542016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3996757662299868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298072364142186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6561825875169616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.7497046181934053, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.384363896850297, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.545900226341666, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6787135103219377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6857001425177183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.384363896850297, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: identity}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.240186032027942, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9814163138829632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08330306497259055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412787628649445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1106611511366806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: -0.19437236989833773, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.384363896850297, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5976173900774815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3037720603625292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47081085207889284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3976253366473295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28275876231590824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5534890084339674, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.460210706419857, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -2.237016525333681, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.334572640487364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8610149811181746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7736922710103836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.85167186765659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.1884145049147214, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.501459915579797, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.71127307961533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4245869267848277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.734667307269273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.15829306121346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2754846686883616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6404068343013875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 3.1870229571896505, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.22609253401075, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.681531355549204, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: hidden, activation: cosine}
      - {id: 8, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8089403644557217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298072364142186, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9874537104060548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8471749215007051, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.992916934482442, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -2.310489842733025, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8878031849184574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1581687339546955, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.453455831747083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8261297378317591, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.7920233972388977, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.755809286852877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7881795157043747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2560973742089483, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.4361211779674248, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: hidden, activation: gaussian}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8967270210146285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.12989304106454425, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: -0.7449546282215453, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.486486222484408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1959887251162895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4800746432999159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3358586864623954, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6527522837399238, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.8674085927748209, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27856321803195794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31007529947285384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9985890633502303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.398951624192606, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.14645041195914454, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.17326937171947687, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: identity}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7370039446209837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.1536538005605177, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.780652772405122, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04286253684654151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.840678728876042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7247337695739062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2845824922418365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2181060051769976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.6750786869624525, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0779790922195374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.812734918706938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: 0.9909021140259655, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4103307508795115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8835982712983745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4846478036029827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7583457903519744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1021712263375516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20368469946295464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.137698534251668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9083532551109331, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -1.1374508091961997, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22178428819393498, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5297231423854203, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -0.7121160577765209, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.059482258193535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8533064867412522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.282516640682933, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.298338461693356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2725926461449588, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: 0.47458964634458756, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.47849423272297703, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: hidden, activation: sigmoid}
      - {id: 8, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8606962057953588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4262705821870485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5842893126850661, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30059816061413114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5553884072842887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.530277663214498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.172269201235997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5578075138783296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2726831562286516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2655930834030749, enabled: true}
      - {innovation: 10, source: 3, target: 7, weight: 2.4006450254721834, enabled: true}
      - {innovation: 11, source: 7, target: 6, weight: -1.782839038782198, enabled: true}
      - {innovation: 12, source: 0, target: 8, weight: 0.3526216754955216, enabled: true}
      - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
species:
  - id: 24
    best_fitness: 10
    last_improved: 65
    created: 54
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9916
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 8, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -5.687919119510154, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2507788468929553, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8703106649932657, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.06386381609353375, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.042626419489662615, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.464367773102222, enabled: false}
        - {innovation: 6, source: 1, target: 6, weight: -0.1982283803599831, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6770423722434612, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8479226766274002, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.593404433432641, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 2.2593778275382204, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.6184685455435692, enabled: true}
  - id: 46
    best_fitness: 10
    last_improved: 99
    created: 87
    members: [10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9934
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: hidden, activation: sine}
        - {id: 8, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.21494880616842615, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5780337584011288, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1464971808961528, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.13059695726997478, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.168277774075977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.6669607660132995, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.787886545887021, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5509464099712345, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.843143555021122, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5684990219075496, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 1.7506246048492489, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: 0.19168544853269198, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 0.32134727106379435, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.9988129215550747, enabled: true}
  - id: 47
    best_fitness: 10
    last_improved: 94
    created: 87
    members: [10052, 10055, 10059, 10061, 10062, 10064, 10065, 10066, 10067, 10068, 10069, 10073, 10075, 10077, 10078]
    representative:
      id: 9956
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: hidden, activation: sigmoid}
        - {id: 8, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -4.160345359198655, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.21644346885685328, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1111625326090324, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2115958281677464, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2497440554654045, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.34531307693408414, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.075207714817595, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.976586564327188, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4995578402240453, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.20354474729752403, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 2.3060934032487888, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.554048263122997, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -0.06275088714833266, enabled: true}
  - id: 51
    best_fitness: 10
    last_improved: 93
    created: 91
    members: [10076, 10079, 10080, 10081, 10082, 10083, 10084]
    representative:
      id: 9982
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: hidden, activation: cosine}
        - {id: 8, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.9079852224804226, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.1527945130029065, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.34484573940971813, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.14716123289837602, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7972655843202489, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -4.175593044133797, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6702339324883873, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9099477451627196, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1947769059215514, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 0.9043126812292883, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.622041480051113, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 2.806984314108064, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -3.2882832710270087, enabled: true}
  - id: 60
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10053, 10054, 10056, 10057, 10058, 10060, 10063, 10070, 10071, 10072, 10074]
    representative:
      id: 10053
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: hidden, activation: gaussian}
        - {id: 8, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.784085854844151, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9521236329158915, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9461133866395298, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.86205512322806, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1000905650731029, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6215684727709607, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.063214549508564, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.982217916466048, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.033177307683347645, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.273133249539113, enabled: true}
        - {innovation: 10, source: 3, target: 7, weight: 1.973523139413179, enabled: true}
        - {innovation: 11, source: 7, target: 6, weight: -2.060355563916535, enabled: true}
        - {innovation: 12, source: 0, target: 8, weight: 1.3467046009463701, enabled: true}
        - {innovation: 13, source: 8, target: 6, weight: -2.0065134522834054, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 355
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05951274461760181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4599645304577085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5119589875607379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.760351819108311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.002186828804681684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3452506083917942, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12132812824368433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2510217045950099, enabled: true}
history:
  - [0, 3.705774170885376, 0.06597720899474617, 0.42961954593679896, 0, 79, 1, 6, 10, 0]
  - [1, 8.531191099062038, 0.2778008380448367, 1.1099224885330758, 0, 146, 1, 6, 10, 0]
  - [2, 8.531191099062038, 0.9550324008959802, 1.9909138248316411, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 10, 1.4005429335165025, 2.4407929870579066, 0, 355, 1, 6, 10.19, 0.14]
  - [4, 10, 2.4218555422700847, 3.094295580573272, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.8358058458365678, 2.665188859974441, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.8492371738581206, 2.509179705498019, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9497982063240016, 2.75846567017823, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.7294036268981972, 2.4792664735843295, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.7298784567776964, 2.251996487432855, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.078199791267929, 2.640674863630584, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.568338921337707, 2.958582478905188, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.0410104007990713, 2.637548662104952, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.719880343344207, 2.1257284278921498, 0, 1300, 2, 6, 10, 0]
  - [14, 10, 2.1809124479345563, 2.8272981833464823, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 1.8983554240584128, 2.5108740062705306, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 1.5620964007374698, 2.3441252506578474, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.0691502715430414, 2.513400565678529, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 2.105363278589856, 2.433414313149785, 0, 1800, 2, 6, 10.09, 0.1]
  - [19, 10, 1.87708378163043, 2.4045286780358452, 0, 1900, 2, 6, 10.41, 0.43]
  - [20, 10, 2.544813411115237, 2.665623999613705, 0, 2000, 2, 6, 10.5, 0.6]
  - [21, 10, 2.436139724394674, 2.8474621376037876, 0, 2100, 1, 6, 10.54, 0.59]
  - [22, 10, 2.9170337848226358, 3.300959354386949, 0, 2200, 2, 6, 10.32, 0.5]
  - [23, 10, 3.187733466550398, 3.175648397598523, 0, 2300, 3, 6, 11.13, 0.93]
  - [24, 10, 2.5106526849924773, 2.8961076944724917, 0, 2400, 2, 6, 11.12, 0.95]
  - [25, 10, 2.3687310127643326, 3.365239419486352, 0, 2500, 2, 6, 10.38, 0.33]
  - [26, 10, 1.9294982821610305, 2.749603693748313, 0, 2600, 2, 6, 10.35, 0.34]
  - [27, 10, 2.107205199890833, 2.8853160502566015, 0, 2700, 3, 6, 10.53, 0.46]
  - [28, 10, 3.7918398706968572, 3.3672953699223833, 0, 2800, 4, 6, 10.86, 0.85]
  - [29, 10, 3.240748840441091, 3.470215887132157, 0, 2900, 2, 6, 10.71, 0.67]
  - [30, 10, 3.1408755071460974, 3.407490083997212, 0, 3000, 2, 6, 10.84, 0.66]
  - [31, 10, 3.356542720727898, 3.5779677369900513, 0, 3100, 2, 6, 10.83, 0.68]
  - [32, 10, 3.1817529287794133, 3.5771894486900053, 0, 3200, 4, 6, 10.61, 0.52]
  - [33, 10, 3.452719721723404, 3.5404103393198, 0, 3300, 3, 6, 11.16, 0.82]
  - [34, 10, 3.0790223675155266, 3.547474269881381, 0, 3400, 3, 6, 11.08, 0.78]
  - [35, 10, 3.7132002602757397, 3.693254573979656, 0, 3500, 3, 6, 11.31, 0.93]
  - [36, 10, 3.094478367796819, 3.6796958585807684, 0, 3600, 5, 6, 11.01, 0.63]
  - [37, 10, 2.743400551858974, 3.1929593519328465, 0, 3700, 5, 6, 11.2, 0.84]
  - [38, 10, 3.0656849488634976, 3.170525518960907, 0, 3800, 5, 6, 11.1, 0.87]
  - [39, 10, 3.3573275101263436, 3.4301297310936385, 0, 3900, 5, 6, 11.26, 0.91]
  - [40, 10, 2.756498021497773, 3.0544371684263094, 0, 4000, 7, 6, 11.38, 0.95]
  - [41, 10, 3.0977405655817023, 3.3160786960005475, 0, 4100, 5, 6, 11.42, 0.96]
  - [42, 10, 2.8137678162270747, 3.106845630469004, 0, 4200, 4, 6, 11.65, 0.9]
  - [43, 10, 2.8057623351752254, 2.937450730341098, 0, 4300, 5, 6, 11.55, 0.78]
  - [44, 10, 2.727749342602521, 2.9980903368163254, 0, 4400, 5, 6, 11.66, 0.83]
  - [45, 10, 2.9692082650386618, 3.315622369171918, 0, 4500, 3, 6, 11.76, 1]
  - [46, 10, 3.874369723930264, 3.7902539631214562, 0, 4600, 3, 6, 11.62, 1]
  - [47, 10, 2.6988523226641417, 3.233720843336687, 0, 4700, 3, 6, 12, 1]
  - [48, 10, 2.4845372462813784, 3.2002995851206073, 0, 4800, 4, 6, 12.34, 1]
  - [49, 10, 2.9971414783470243, 3.2114428590173687, 0, 4900, 4, 6, 12.78, 1]
  - [50, 10, 3.01489489979832, 3.257874248802982, 0, 5000, 4, 6, 12.19, 1]
  - [51, 10, 3.123937762016144, 3.313925269414167, 0, 5100, 3, 6, 12.05, 1]
  - [52, 10, 3.1063596099857413, 3.387846556617494, 0, 5200, 2, 6, 11.76, 1]
  - [53, 10, 3.2713076015154376, 3.4121402314741993, 0, 5300, 3, 6, 11.65, 1]
  - [54, 10, 3.053012472253548, 3.2186943302316053, 0, 5400, 5, 6, 11.32, 1]
  - [55, 10, 3.0063710466757168, 3.471683469272089, 0, 5500, 7, 6, 11.34, 1.01]
  - [56, 10, 2.927219818473775, 3.303980491055805, 0, 5600, 6, 6, 11.33, 1]
  - [57, 10, 2.383545976941124, 2.9261546795468, 0, 5700, 3, 6, 11.37, 1]
  - [58, 10, 2.6992734160571694, 2.9574086153472563, 0, 5800, 4, 6, 11.49, 1]
  - [59, 10, 2.888774636217538, 3.464903427779454, 0, 5900, 4, 6, 11.29, 1]
  - [60, 10, 2.632511289118375, 3.1379428756800287, 0, 6000, 5, 6, 11.47, 1]
  - [61, 10, 2.8814175689238204, 3.0471694575206563, 0, 6100, 3, 6, 11.74, 1]
  - [62, 10, 2.436632853059633, 3.003098261373067, 0, 6200, 3, 6, 11.66, 1.01]
  - [63, 10, 3.006736116902882, 3.0464194082982017, 0, 6300, 3, 6, 11.55, 1]
  - [64, 10, 3.038289390558852, 3.491660830167496, 0, 6400, 3, 6, 11.55, 1]
  - [65, 10, 3.3526491253019044, 3.5343380756922533, 0, 6500, 3, 6, 11.49, 1]
  - [66, 10, 3.4845377727496714, 3.650776171240542, 0, 6600, 4, 6, 11.41, 1]
  - [67, 10, 2.824614955302601, 3.30075598547005, 0, 6700, 4, 6, 11.32, 1]
  - [68, 10, 3.1097014817874338, 3.2934681096362364, 0, 6800, 7, 6, 11.43, 1]
  - [69, 10, 2.9127772786170505, 3.5784899867931337, 0, 6900, 6, 6, 11.39, 1]
  - [70, 10, 2.7182770023024148, 3.1467406758215013, 0, 7000, 6, 6, 11.42, 1]
  - [71, 10, 3.0815690113763092, 3.6813327730831826, 0, 7100, 6, 6, 11.7, 1]
  - [72, 10, 2.6372915692916807, 3.4405110862708574, 0, 7200, 6, 6, 11.73, 1]
  - [73, 10, 2.773939117555725, 3.437048658098344, 0, 7300, 7, 6, 11.51, 1]
  - [74, 10, 3.4315184821299844, 3.3500188424339323, 0, 7400, 6, 6, 11.43, 1.01]
  - [75, 10, 2.884260604390218, 3.327518618022328, 0, 7500, 6, 6, 11.41, 1]
  - [76, 10, 2.552641873979043, 3.4097133092146525, 0, 7600, 6, 6, 11.16, 1]
  - [77, 10, 2.8720249432079794, 3.3853440242768293, 0, 7700, 5, 6, 11.21, 1]
  - [78, 10, 2.8191663119414643, 3.5984571700619914, 0, 7800, 6, 6, 11.46, 1.01]
  - [79, 10, 2.934107103265583, 3.11502134307834, 0, 7906, 6, 6, 11.27, 1.04]
  - [80, 10, 3.648234480168826, 3.6566044236115998, 0, 8000, 6, 6, 11.38, 1.04]
  - [81, 10, 3.6873538221717994, 3.682026475815851, 0, 8100, 5, 6, 11.46, 1.06]
  - [82, 10, 3.40642700028712, 3.7935111796440144, 0, 8200, 4, 6, 11.92, 1.18]
  - [83, 10, 3.0850167573683613, 3.5480202513416117, 0, 8300, 5, 6, 11.97, 1.21]
  - [84, 10, 3.2940917360292024, 3.740738536218245, 0, 8400, 4, 6, 12.03, 1.23]
  - [85, 10, 3.5455929208113623, 3.8141801443509435, 0, 8500, 4, 6, 12.18, 1.26]
  - [86, 10, 2.9522567092195318, 3.6591228807222844, 0, 8600, 3, 6, 11.97, 1.22]
  - [87, 10, 3.601733073192552, 3.796772797408593, 0, 8700, 5, 6, 11.82, 1.2]
  - [88, 10, 2.4303953539446748, 3.173009200682131, 0, 8800, 5, 6, 11.92, 1.18]
  - [89, 10, 2.2879173115271474, 3.0468166550366704, 0, 8900, 5, 6, 11.76, 1.14]
  - [90, 10, 2.499078522653415, 3.073570169137279, 0, 9000, 7, 6, 12.17, 1.29]
  - [91, 10, 1.8901780984017464, 2.8009747938650995, 0, 9100, 6, 6, 12.39, 1.43]
  - [92, 10, 2.3047332760951873, 3.0749074653387805, 0, 9200, 6, 6, 12.09, 1.26]
  - [93, 10, 1.9871081188030206, 2.7894728577596317, 0, 9300, 6, 6, 12.52, 1.35]
  - [94, 10, 1.8718493550974855, 2.5028056856481324, 0, 9400, 5, 6, 12.95, 1.51]
  - [95, 10, 2.1840094062314437, 2.8377148055341928, 0, 9500, 6, 6, 13.05, 1.59]
  - [96, 10, 2.8895008425525845, 3.2018978160833322, 0, 9600, 7, 6, 12.77, 1.52]
  - [97, 10, 3.17743328797553, 3.5360901814741363, 0, 9700, 6, 6, 12.96, 1.56]
  - [98, 10, 2.54547856519514, 3.368752966825349, 0, 9800, 7, 6, 12.57, 1.45]
  - [99, 10, 2.7030831348469495, 2.981017141489378, 0, 9900, 6, 6, 13.05, 1.67]
# checksum fnv1a64 8262288c29a5ec7d
