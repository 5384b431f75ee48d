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

rng: 13937207325019910954 10192971124660535662 1169548848778704419 3935868572138392636 4973723065110145864 8023556216625958217 15253086073465987502 16936320574498167128 12816643258206854812 16836995464993455166 15304401811918066794 16142066250311515267 3725201488497565483 8920514298090433187 4609608025031583094 2046963639382092823 12185651014528384759 15645893956098002131 4413471642172347065 18276604216068091330 11683354625149356488 2770448183273056422 10045702836492304338 3269121023137635395 4276066528228613925 1492949591456890732 13741333992138806462 18303915997013736628 17973348143842657619 816454948467328245 4768679466878959883 7109331280156496610 18334858966720918017 3788722080633643409 5361533624993187483 5514959227644893364 12387130183309607954 11392710377134275245 1315510706807916582 5399695860885215309 6523451032027011220 1302659411710300883 18011850090776215467 16174574750468417291 2695356803701205744 14551929506462774070 12561371692116271480 11134545201602850510 2410994464580665476 11044141426858184735 14771938742557839204 7011950756070588128 448802429650950817 11571992998625425823 2640759888382946396 7091313439410970566 16893858259538922200 3585625544272566058 11273280862367570666 5239457235593383604 5275214177550300301 15753586585863299698 6015135093754798724 4608232713231124491 11842987333874191541 6584990968914612896 5459955788342488221 9162199924196582075 16165550491045354050 13759700549855064724 1361566141122996006 14012826100412087311 6004731154624079601 7573916572668137210 1504920136794111048 8327799450482824534 3454355940269560257 9311319211129177772 12464544593234615100 7640284898648587375 1821786910990892464 9843651951883614622 1795703827623819164 10305899025588634511 3339239155240800757 15801902291208813820 9531486368378604303 8770239548746342440 11986950037999925287 16346746748113083212 6560048997357426981 353767468698632413 11207417385893147997 12110976903627811709 2219827669264701364 4284472376293745056 15071035268567649477 4454311889702987957 14721977561393164703 1136652868353814239 8136356634964171699 1138870623924412995 17329972012718117154 9173583556551999965 17798437500628315220 638448099164900615 959665590688223709 4748748904604908075 5908416306083725899 165195724989302025 9931194036256867748 480728301170962902 16078136634873381759 18433591002424393390 15418623028688163723 15355118341987189130 18097897349545974707 7373293410045108862 1738127602334210186 5360156827612377662 4954962655352075783 7474364898956909579 14889170457521963380 17445058170522293900 3930298911330667993 5767967554093452372 11069831722843348885 11174213207973343669 13618545066988280279 10278083295721366664 10519415245199937891 6797308672051925091 3147579203123860559 5933177250872485862 11532911371064674758 72674800306549422 13004181495789172241 5067361362165172410 6501241068573956324 6743303828377643073 12966147859531358292 18261286838957607296 12767571897078940878 1379547895277585341 8342062536805612200 17139666104130635891 7042304322299949052 9730806494567403991 15287386747382807294 10723639971695589313 14736640383685691524 647586000745289385 1911247386083059133 7434946947224001507 4548302535385594008 15664304961836530496 17976351945318735506 122476647377546436 17919362413981363884 16518934475135722920 3730218099236612807 2704537642560088476 4604606731470578280 14921455768880652468 8929150036180691310 14451425769973826416 10504466487703281075 15702920689229896185 15269689661912068425 16953622340593655473 16845332519794606322 3230888231669852294 8478289227382711427 7711510075625133318 18375449795036953769 15856393253895397694 2676805127604353415 14960855901362013958 13178284053084914833 9312828511384572091 17906445531092425681 6568624449982354186 5689940227385262081 190759378352190637 14101888344158340111 11741619422271438554 4791133235416969376 848704827425604146 11586386941132687902 4746868105289994810 15041163272672882380 6752477104783728501 17460488438221896397 15179526770306996702 7018474473611723216 3988420350265181205 3224361181372317902 18291119655191265917 9040293199031479968 14173139727320129434 839250646773456836 16384016153841634248 2323920053822630009 18300660653478807553 10300755157183866811 4979816662988061012 6758790143546364531 13028209269769088321 17683074263273247299 17335654544584557050 9987374660309759035 9560521204393013174 11248027054736753271 1562180401417268819 13948207041237925800 8526953196300642865 11797144168422322695 12267628805269059169 2001979073576733497 10951806203966233181 9073521848030405858 11497537579736501788 9464047603668098952 2708765910081481106 7731998440034013389 1835990568364281565 14525376280502932834 15834672163983396349 13714481893468089839 15112754823549274997 6931019833937999259 11395581526299235255 8875596620383541076 1484772680711958941 11866640558629247512 13320116688937942699 8736831414751890178 8275048164178639392 18328185331340999276 419589795186934895 7403672325678050743 14832890341265327309 7095111383608101762 9221209003360546525 12187969552971444034 6140609925598250691 5229988207372430884 13816929303463300583 9197760235398960272 9134965304446875140 15493444924441310150 11401387907490894625 15808383462540928370 6990540404910513503 13472312193705009206 12671069507233757571 3050541074228690768 10138107707271338418 10164408488891158910 13172605890918371964 8071067055892962010 12975908271705413075 15113014627596738904 5936275175227523665 6392062540205255933 14325861710238872681 13175650555386700855 11904629711414690615 5124028635129282619 3357871230934259890 15553968156447300848 9785546567128945544 97442003867694350 16822607597459552594 16406763559278666379 2981079088120082879 10699283168896366156 3255470982537360859 11817968679233042864 12454241890125281928 2675157170373509776 10038330235675944219 5898569274651110048 825082056685158257 10070153335331900899 2692769182669214214 1082084420776707057 17824811770187160552 16968235856144887287 17082570801445008537 3923198627925576382 3826831738415200846 12665838763005033549 1832844175087230759 9967561407647759534 8863214402145406174 1803782382667166729 13926185412453039446 18334959472492754490 4269408763493453204 3901603500934410904 1427226124885848232 15190410031861773661 11111178828492778601 5734470993781530990 11067112840995169471 9664565782700929502 17583757560848086867 16904497802132615083 2016709833482287382 8124845395664212720 15325444192982000341 170
next_genome_id: 10100
next_species_id: 151
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 5, 27], [13, 7, 29]]
  splits: [[0, 7, 10], [1, 8, 9], [3, 5, 12], [4, 6, 11], [4, 7, 13]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2760287874990492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.052483185000830046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.46883378422274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10241789930732725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4717631595812484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.933377384231389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6307284267628868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.015771428963784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38273038877157384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18594202222186507, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2690079800844446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4307473462403157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2003655877577517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5212027671828567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2421502378235256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5214466211712867, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.49128614843687085, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5022882750248434, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4361446434346088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.052483185000830046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08490244596781138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.014565979465806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012971511522511761, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.45739738262058, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8193704615831807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.227875781829629, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1814731378840193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.016372027074895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.07637737735435812, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.235983859905986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.333853686316655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7810264754320287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12057103107508799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14264391324477954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9117070486402828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717535868426733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3583865602094072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38273038877157384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6040234281629073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8280954869850221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08017165313531893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2137102924470808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2388202679001687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3965123172249323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2555501753907794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.843762062199725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7930018749335728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9155602035423138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6060303444433184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25404149657688957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.014565979465806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42054439256835585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6307284267628868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8645414243843321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2300449481611047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8952718936764915, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.664752872082802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7890581822094014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0838210455154558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7893749837442675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22366023604748897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.764530753409095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5309930580378197, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.826107827555438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8150222077033789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6097757132794515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8748261399225226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1860195901965838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.266058555806972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.741859149680551, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0431388583745496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2989706329496004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.005197887949268953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9172753609522433, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9797135329611417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4606159086295747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4917968894129483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7228674138622495, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10652067602799553, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6946413312720684, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0321782535259143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8910932021743307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.44672928048468546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.189601165737244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8373019192013355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8067584390907108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.04480190296477343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8740069659950944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1469565827188204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5722402859692224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0598440576937098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.843762062199725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.168029059120968, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.008574989549315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2263591326757968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0577074587494013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20685428713198786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6608685061721254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1467700945799844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8642205212759575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4682662552977517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.172415557851763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6060303444433184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7819433478647488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10309518306667642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.688464088208776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5887109563484622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.933377384231389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0577606883285022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3583865602094072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3107505736848317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4361446434346088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8585090140655227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.014565979465806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6714890614188944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6000930225746227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33584224684481345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.348031373381028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.284770001049215, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3492314001575406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9303983844202599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.06802923956059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.291286957793225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5120850181299921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9141008938692736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2153063477026431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9058844532877206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14087742095233002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.45710684967454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6040234281629073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936689220832255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3116486655767765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12898445792832938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9442874992217432, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5883839733499534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6060303444433184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7819433478647488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35527221703537126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6844364197512096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0850938199383805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.967571097611268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.944964660992095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.574797172896227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.494798438235745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8053469924030656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3652759454920751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9827540814110276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8355038133513972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.949765664532486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3757951372219457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0884815885510566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8398562292803189, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2327991733449375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6647150205491631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8081486519923524, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35842678192898564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8577239998471904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.88305161671611, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.089224213623195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6046610498030879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.493552104021508, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40401490462383494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0491724448094768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8665884769577181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.37093899887926995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2822687666513612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9012545031386416, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5205409678949788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9758774701662387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3757951372219457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8422583763223497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.066679901776373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4697883368904663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7136065960349325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7594506434328314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7706589785361038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6771649587251822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3493716133078713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8721520852799983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.090747604584739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.740557035020617, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9118949556403333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.341627307701717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7148085768543486, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0641289457127914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6072330334255414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7231224366662894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9793527554985788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1637355771402167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.941502660038015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8645414243843321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.21270592068783878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5022882750248434, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4097155535780697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8599330713591866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9148914444969831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7166146372963051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8050626129301501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5883839733499534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.702867575543432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.9521498866063838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3650219667272821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26014014383868483, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1469565827188204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9927962862270033, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.1453798929037466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9490413526091339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3206386206701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09090488013124443, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6744825909511288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6828346321817214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1415072682929717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1474379772471277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7421070025403625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0235506898110103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5745794229850358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2351480748203203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8645414243843321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1886070432174125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0905971862892623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.176729817086228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5338907920820437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.033827891501657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2059564408927061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2753219342582316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4561563627597288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9118949556403333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6568263708449236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7148085768543486, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13907224827897924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.567172102553255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07564886284370309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.254530423695293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4298037942577447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8435580767518425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9490413526091339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8085933677766434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3206386206701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8388807044888793, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9594306500515607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9268314803115555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.833316970835734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.039891798672668, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6597317254726804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03718537677247241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.001919349739692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6040234281629073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6257990411721326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3527939758144485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1469565827188204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2176853309861508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1120701647196611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17440126515338816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.5277117422500157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09491923157242299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.877530419331449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24105950431555956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4993782981635047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12899291947715041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8170592374817853, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5252024550270221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7136065960349325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6454288614063091, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7537223648778624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7436843218084869, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5065926457571273, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7181544614710196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220325710717389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.567376024857621, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26330459452197297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.333853686316655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5772895607313366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423713782236391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2575708001235044, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1102431930829346, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2688101240167602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0618889920578365, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8694464481922074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8852608611969413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4614517071940776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.015693980371139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2621360760340109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8504470409070717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.503981319691205, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2711418658008253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6016139737363504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5659211309859791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9797135329611417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.173034488947573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7294900346651069, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5252024550270221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5509618268607792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08186762823863583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2856712200881626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3460727174089087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5060772774159084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.018191058405981564, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6679508583359017, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4789097282524257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09135623730900932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0566025004443705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9036302986805085, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.003514706021910119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.02965410147178696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8067584390907108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0200196271357276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8527957756953148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4213157794131725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2887325359179955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1775529907489932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.74248789143329, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5099915901988301, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2690079800844446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3248263758156857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8712542495792347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.378757194508115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.254530423695293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18700007806838295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8422583763223497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8435580767518425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3206386206701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8298425087538127, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18326731199534108, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1552692372600184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6533109626644142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3588449566716883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.933377384231389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1676861776123502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.806614749935515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3583865602094072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2625004471571901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9303983844202599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.562022816174681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.283082237454387, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06867665428344924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1106447035772042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9172047075631149, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0973720741942645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.608645320662927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6518523410762793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5808059474810328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2489212941622914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4808502093009282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9581865431655052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.35462946651267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.052483185000830046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9410521906404054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31834351660972154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2476803771560054, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7748868723151132, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.718336486553624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38563221433999106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22328155154278206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0037186659590358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.546834489790468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8645414243843321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9942061424467641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21376169848879237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.842825123892326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39924065370422096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.225184390213988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1687598976740126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9710919129611599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9120497721250125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7775849222097361, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3815070147324686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7114360914515513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00835894327544967, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18401472892854684, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2272024581639545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4515485687786414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9765301736587625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8491146037021875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0741770211684978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9415749235130724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2508794945030959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5057003473571345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9710036589425337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2548514496912817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8740069659950944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1469565827188204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1687598976740126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.006826317249523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.604411807237557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25764378106044894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45323166286141026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2946645337162751, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8567336100581466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.933377384231389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26159392962602146, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5507694944970323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.009819389188166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4361446434346088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08446520066029328, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6557568550822932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9303983844202599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1729914222507878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8787910419882299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4557750236703046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0633974055442326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6518523410762793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5808059474810328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.336839014476948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4808502093009282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06727722632715794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2758803651784033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3642133617565478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7528975653778658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4315700922015748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4690313477602843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9758774701662387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.647626565061099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8398562292803189, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3407604932633074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34521657473241685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8870892019466801, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.538407562586063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7234839476356831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6215374043728603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7256440445696477, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3392735486182832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2136421673908468, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6933073232846129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1638907926671225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0261118870903232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3248263758156857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8447864291760231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12899291947715041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6814275912744462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9797135329611417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4606159086295747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5252024550270221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7136065960349325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4361446434346088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9428118965556823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7804387267235531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0654191925300722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6307284267628868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3259263111303108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.11904714713756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.407155714238467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5799979807879854, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8115348483677436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0524341240567336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5432685783013936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7620480152174265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4031951274633408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5555620651449193, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7774317179908414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6879387868410087, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.333853686316655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0495675079001066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4867498714697115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9477766219190922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32174379896618954, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15868864755642165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1130537134417533, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14861785229753144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07622892982549667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2690079800844446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1915759017425607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8030674894775034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.397052130920608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.254530423695293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4749755035402248, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7375116518523313, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8435580767518425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.30140397494518056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5931736144128849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3206386206701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7260008127712492, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0734442521819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13428305052913725, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18185994026516655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27747484276073653, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8843565404519589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4521477683726873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6948991752662729, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.199080402728461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6856076090036338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1263103239867773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8017630360296379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5883839733499534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.006826317249523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.296124919161622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2783813304003723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8508004486176388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5901466189488003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3460727174089087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6285676859776161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5812085141723513, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0633887909360038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.213878408055393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3757951372219457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2753219342582316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19071901436411065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3228830702283021, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6098677121698884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7974348067166784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7716023500823499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8067584390907108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8809087560612388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3460727174089087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.843762062199725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.218086623189125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8198958808973317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1714380376916758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5022882750248434, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34719935494755694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9232510247240937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9423638871632671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9568657293342584, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.013532460935655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9303983844202599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.389090138291523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.291286957793225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1119852391165754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25654447444371775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6518523410762793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1570033240868076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4808502093009282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.764135477210335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24455629800693424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3147950701396491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9866806352203008, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20725664745697903, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4361446434346088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7403199850745334, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49277835790121466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3733301480985808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10241789930732725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9657382279416277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3551930336238995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.275222664976424, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3497619580152078, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5794648445639681, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2145273096537511, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.542215658867648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6669013256155345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8781267395712464, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9574009733201179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7353594957198952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8825132518006804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.571404859138875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36894981636760504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5275691386762866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.585095705569084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2579661401667408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9548134456548043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.014565979465806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5792755911306079, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23087553093387336, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.66156368612623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5772895607313366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35527221703537126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9487127157504351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5583765027317895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423713782236391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1101442379949717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.944964660992095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2723288883485124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38077132148911685, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2798275498841441, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5615391156805095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08111375419587996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9587368893497943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2989706329496004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8553602536841731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3224445918803396, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9857190199951923, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36669752197857586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.660995016354989, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8081186524372375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5509618268607792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.057134539216328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30257737611574875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.030574684955399972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4848787446188987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1403403267640462, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9847814333696772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.358078584862229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7322533014793953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6679508583359017, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8348162812070689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.66156368612623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3923966389307192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35527221703537126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9487127157504351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0850938199383805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423713782236391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.32418212442148664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.944964660992095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.654750897296432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9941073938653516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0947374921883135, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07829906468561726, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5238149296376269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5684174306185595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8740069659950944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1469565827188204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1687598976740126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.567705062020618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7268365533888685, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46917085234621386, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5252024550270221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.853956064064894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3692069011546977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7915980387386876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.98042853558232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.836704548877879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.38238124822188035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8669679572198149, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7819433478647488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3320997777293859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9443925492144134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8508004486176388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5901466189488003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2797746426642622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.198820334204346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7410111407900692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18240673614069447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0022491161339683874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3850849498834076, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1687598976740126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1717392967994886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8213835168337, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.604411807237557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.273306889679114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7286863211763172, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5062858042475792, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6990571404579572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5432172317981383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0114737164267538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6695249155344456, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9695990566650315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19873520050006216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0482477512702304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5399698751051226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.650778810651638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5883839733499534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15350556231817758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.110266235989374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7929781539140147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39130295845393404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.322671804623461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1849421912888095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40795571866129837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32201920064147815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9561455036073007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6276824094363767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6251763231628735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.359427992681814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6254807443386922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.08319617990108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45441385828329234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2989706329496004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9797135329611417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3616631156979528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5223727906746638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1181908755583565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8030674894775034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.1712830794295073, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.34159898881082185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9490413526091339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1414596588646197, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2357085618186456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0812489625992072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.313738796242865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9648867546563955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9484507156199322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6517360910130934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2421502378235256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9423638871632671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.443082560767579, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8508004486176388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5567478198378703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11655223247815738, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7043592386936351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3393728509779588, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6647150205491631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14124499858619033, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16388551511746097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7585041559248644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1051405092242984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26696591047262497, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6728915536290303, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2711418658008253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.762130344999614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4387679491122667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0524348232132494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8740069659950944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15014378904679831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26450132584498753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4271327871639854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8398562292803189, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.006826317249523, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.27696379348510203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.604411807237557, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1997611946651103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08961057088097141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.962496474651529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3337092304978207, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23437356034943474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7832519876525004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5537621976555909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41414334947067366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15120747039527266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6781004910525013, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.66156368612623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5772895607313366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008915547296519277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9487127157504351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0850938199383805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423713782236391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47590456611058807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5896645851412707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9941073938653516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3174090730706127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1403799713468894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7516136776472676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0401382362034375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0907987022697674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3493716133078713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2753219342582316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2711418658008253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3412228769637995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.66156368612623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6610517666605706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35527221703537126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9487127157504351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0850938199383805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3548953233872723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6346007312259773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.944964660992095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9941073938653516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9797773211566794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8821299574292554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3018509953956476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4589049522712434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4120412809907978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.504052837808129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.841726974357732, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5284578186822833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0567592437192612, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9645605704240676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14774442532545407, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4320083652055509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5197082721941854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9900945125187139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1525926926311305, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.985068009855308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4839617131322726, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48597663337265407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4941952751558676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3293499054204476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.008631899928936537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1790277325484648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7304578521237614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2989925461800482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3576884380347227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.603901473333118, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1860708889628609, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5268550109551937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3012629152223345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6508476094432902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6625550857838823, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3460727174089087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4464991242158676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4089012069531895, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.042699360965813, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19971046704268663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8030674894775034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.397052130920608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.254530423695293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2726075222258505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8435580767518425, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9490413526091339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.3206386206701644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7260008127712492, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4884276482507008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29627122394719874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29622276741074516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6129046600678685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6836360956164393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9423638871632671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7136065960349325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43849320532859726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4613508384011502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4738347015151377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23331579092781074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10241789930732725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6714253455372485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.024271377177441655, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5751324211059266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5251080831219883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1230208288327157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7710729912913918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8675777163876472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9487795089239484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7906171452483408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35335352170911394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14653287202184334, enabled: true}
species:
  - id: 28
    best_fitness: 10
    last_improved: 24
    created: 23
    members: [10000, 10001, 10003, 10004, 10006, 10008, 10010, 10011, 10013, 10014, 10016, 10017, 10018, 10020, 10021, 10022, 10024, 10025, 10026, 10027, 10030, 10031, 10033, 10035, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10046, 10047, 10049, 10050, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10060, 10061, 10062, 10064, 10065, 10066, 10067, 10069, 10074, 10075, 10076, 10077, 10078, 10079, 10084, 10086, 10087, 10092, 10093, 10094, 10095, 10098, 10099]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.3126276620432202, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8753856628783838, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8228669559932014, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0966524161232418, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9775210772509608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.23075684386550016, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6174890932334787, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3143228247527041, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.952534076812934, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.34914430509102434, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8239924563388029, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 145
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10015, 10019, 10028, 10029, 10058, 10072, 10082, 10089, 10091]
    representative:
      id: 9959
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7637935379610108, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.35934012832463447, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.44410343945784286, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.1305950736606967, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9035325583950984, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.5625960453223646, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20892127550555462, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.056146326321034834, enabled: true}
  - id: 146
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10012, 10045, 10048, 10085]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.425838073548009, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9781183725498737, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6714706680618651, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5014043602437976, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9055440771334277, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6056236253503545, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9537819362043765, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6316840384436634, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9796596070646691, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4203350284921222, enabled: true}
  - id: 147
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10007, 10009, 10032, 10034, 10036, 10051, 10063, 10070, 10071, 10073, 10080, 10081, 10083, 10088, 10090, 10096, 10097]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2690079800844446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4307473462403157, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2003655877577517, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5212027671828567, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1169833159933094, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2421502378235256, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5214466211712867, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.49128614843687085, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5022882750248434, enabled: true}
  - id: 148
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10005]
    representative:
      id: 10005
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6040234281629073, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8280954869850221, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.08017165313531893, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2137102924470808, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2388202679001687, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3965123172249323, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.2555501753907794, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.843762062199725, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.7930018749335728, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.9155602035423138, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6060303444433184, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 149
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10023]
    representative:
      id: 10023
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7594506434328314, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8356881161081453, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7706589785361038, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6771649587251822, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3493716133078713, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8721520852799983, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.090747604584739, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.740557035020617, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.9118949556403333, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.341627307701717, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7148085768543486, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10068]
    representative:
      id: 10068
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2145273096537511, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.542215658867648, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6669013256155345, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8781267395712464, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9574009733201179, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7353594957198952, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.8825132518006804, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.571404859138875, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.36894981636760504, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5275691386762866, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.585095705569084, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2579661401667408, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
champion:
  fitness: 10
  generation: 17
  genome:
    id: 1748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5228986127380746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9819945436781388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04667696375603411, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45606106979403904, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10198433984684341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39220902768421984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
history:
  - [0, 0.8900959477733664, 0.00908138530807356, 0.0885547358207041, 0, 80, 2, 6, 20, 0]
  - [1, 0.8900959477733664, 0.01313288518729439, 0.0931394594217471, 0, 100, 4, 6, 20, 0]
  - [2, 1.1235646486990112, 0.032480143967496135, 0.15796610559936214, 0, 210, 7, 6, 20, 0]
  - [3, 5.893154065116305, 0.13360149924790288, 0.6957913291926231, 0, 360, 3, 6, 20.01, 0.01]
  - [4, 9.943410065282874, 0.35873158785563725, 1.5593811758739784, 0, 418, 2, 6, 20, 0]
  - [5, 9.943410065282874, 0.22548052508793948, 1.1237712180694508, 0, 500, 1, 6, 20, 0]
  - [6, 9.943410065282874, 0.16098751896868518, 1.01538610965831, 0, 600, 1, 6, 20, 0]
  - [7, 9.943410065282874, 0.25479993969455383, 1.286868459870499, 0, 700, 2, 6, 20, 0]
  - [8, 9.943410065282874, 0.26916175841425755, 1.2772976407901462, 0, 800, 3, 6, 20, 0]
  - [9, 9.943410065282874, 0.31509868792680523, 1.6285287090949105, 0, 900, 5, 6, 20.01, 0.01]
  - [10, 9.943410065282874, 0.29144394689922826, 1.2552756434773356, 0, 1000, 2, 6, 20, 0]
  - [11, 9.943410065282874, 0.22683108717362405, 1.1878711234144892, 0, 1100, 4, 6, 20, 0]
  - [12, 9.943410065282874, 0.20116689855851366, 1.1694451667119545, 0, 1200, 5, 6, 20, 0]
  - [13, 9.943410065282874, 0.29088059188028276, 1.375868681089302, 0, 1300, 6, 6, 20, 0]
  - [14, 9.943410065282874, 0.39001450797979287, 1.3469044080941648, 0, 1403, 4, 6, 20, 0]
  - [15, 9.943410065282874, 0.29669035091998325, 1.2789107226147962, 0, 1500, 4, 6, 20, 0]
  - [16, 9.943410065282874, 0.5305004610688207, 1.4075696389385863, 0, 1607, 3, 6, 20, 0]
  - [17, 10, 0.397056863835745, 1.6563391758442902, 0, 1748, 2, 6, 20.01, 0.01]
  - [18, 10, 0.4314051103040826, 1.4208917325181973, 0, 1800, 4, 6, 20, 0]
  - [19, 10, 0.3713425049114967, 1.492707413584073, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 0.6019432095183364, 1.8019824314236057, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 0.6687927638824733, 1.819785342686601, 0, 2100, 3, 6, 20, 0]
  - [22, 10, 0.6985721668577954, 1.8848312673193024, 0, 2200, 5, 6, 20.01, 0.01]
  - [23, 10, 0.7481715392082974, 1.9592114593253005, 0, 2300, 3, 6, 20, 0]
  - [24, 10, 0.3300022548238209, 1.3898413241166014, 0, 2400, 7, 6, 20, 0]
  - [25, 9.958039887995149, 0.8723189686298554, 2.0235631332225497, 0, 2593, 3, 6, 20, 0]
  - [26, 9.958039887995149, 0.608417639507775, 1.6408405439631046, 0, 2636, 4, 6, 20, 0]
  - [27, 10, 0.6243315529059466, 1.7423279704374381, 0, 2764, 3, 6, 20, 0]
  - [28, 10, 0.5772611617488104, 1.6384888203940993, 0, 2825, 5, 6, 20, 0]
  - [29, 10, 0.5140652761283846, 1.6859746908246318, 0, 2919, 4, 6, 20, 0]
  - [30, 10, 0.616412380376516, 1.7244793277005956, 0, 3046, 5, 6, 20, 0]
  - [31, 10, 0.7006400141708324, 2.0137513572623904, 0, 3124, 4, 6, 20, 0]
  - [32, 10, 0.433020035021033, 1.5375125577451634, 0, 3231, 4, 6, 20, 0]
  - [33, 10, 0.2922127529077747, 1.2090961152350945, 0, 3300, 3, 6, 20, 0]
  - [34, 10, 0.3584072042428695, 1.2879894354094676, 0, 3400, 3, 6, 20, 0]
  - [35, 10, 0.3734064595383917, 1.3310407740197048, 0, 3500, 2, 6, 20, 0]
  - [36, 10, 0.4764534132326865, 1.4287105827507625, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 0.6488746997473234, 1.8203690313436354, 0, 3700, 2, 6, 20, 0]
  - [38, 10, 0.397221170026017, 1.4256592358052904, 0, 3800, 3, 6, 20, 0]
  - [39, 10, 0.5253305215079557, 1.6713176094430922, 0, 3900, 4, 6, 20, 0]
  - [40, 10, 0.3925466985708153, 1.4252381862998402, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 0.3941869180292899, 1.399630334652451, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 0.5170518118863158, 1.4460219125305798, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 0.5923986076964476, 1.8843893623858337, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 0.6327758492859005, 1.8217354584503842, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 0.3881861752956727, 1.5366129022991017, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 0.6051702750200763, 1.853691093112158, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 0.627570316985749, 2.1700135108168817, 0, 4700, 3, 6, 20, 0]
  - [48, 10, 0.6381647518685658, 1.9528708853347037, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 0.8890445355273775, 2.3531737648981585, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 0.730244226305175, 2.0835880002147813, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 0.8536932960263853, 2.162251030592044, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 1.1983251067596281, 2.5270435257809774, 0, 5200, 9, 6, 20, 0]
  - [53, 10, 1.0600099341741984, 2.3620434689645937, 0, 5300, 8, 6, 20, 0]
  - [54, 10, 1.0760726238200313, 2.4556369357888213, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 0.9630889897131736, 2.533328561940025, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 0.7149004331963934, 2.1384325077142354, 0, 5600, 8, 6, 20, 0]
  - [57, 10, 1.0951470803339471, 2.5648541602221835, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 0.8743541229398433, 2.3185602109947108, 0, 5800, 7, 6, 20, 0]
  - [59, 10, 1.1462484417148289, 2.6258011385269233, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.8518541581938736, 2.2198607241314723, 0, 6000, 6, 6, 20, 0]
  - [61, 10, 0.7537490321041157, 2.222694817592468, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 0.7695664364872221, 2.070025694529876, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 0.7367552901879937, 1.9147183867503925, 0, 6300, 4, 6, 20, 0]
  - [64, 10, 0.8929923274166067, 2.1320281672424253, 0, 6400, 4, 6, 20, 0]
  - [65, 10, 0.8642368366529489, 2.2033616167379657, 0, 6500, 4, 6, 20, 0]
  - [66, 10, 0.7888072217212485, 2.25054687455126, 0, 6600, 5, 6, 20, 0]
  - [67, 10, 0.6453117374673107, 2.033631677806157, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 0.9234870217483568, 2.4253202562108522, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 1.4416822233370967, 2.434037456211116, 0, 6900, 7, 6, 20, 0]
  - [70, 10, 1.1756382526564841, 2.415220240312083, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 0.8755477944315261, 2.1939599425885645, 0, 7100, 10, 6, 20, 0]
  - [72, 10, 0.7140923346262076, 1.997869986426047, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.371710402872447, 2.4780922165744115, 0, 7300, 10, 6, 20, 0]
  - [74, 10, 1.8383695697003086, 3.1529737932786728, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 1.4795340999249638, 3.0930992486897972, 0, 7500, 10, 6, 20, 0]
  - [76, 10, 1.6914058666678244, 3.1995465438350355, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.240604236121783, 2.6891904949396364, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 1.4373754995595371, 2.868660200267036, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 0.9500781531894573, 2.408568367583715, 0, 7900, 5, 6, 20, 0]
  - [80, 10, 1.320421568973878, 2.7351477481121753, 0, 8000, 5, 6, 20.01, 0.01]
  - [81, 10, 1.4073553485763757, 2.774809811577558, 0, 8100, 10, 6, 20, 0]
  - [82, 10, 1.8052082996858696, 3.1361753967944743, 0, 8200, 7, 6, 20, 0]
  - [83, 10, 1.3995718574192848, 2.9447794352408927, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 1.3437640644299826, 2.956333528725753, 0, 8400, 9, 6, 20, 0]
  - [85, 10, 1.160409387064314, 2.862821273203035, 0, 8500, 8, 6, 20, 0]
  - [86, 10, 1.42329639832948, 2.9381529263752078, 0, 8600, 5, 6, 20, 0]
  - [87, 10, 0.9515638568668535, 2.371227586136009, 0, 8700, 4, 6, 20, 0]
  - [88, 10, 0.7364664870357974, 2.2469450897768177, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 0.8422617332161288, 2.1637891504659703, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 0.8489946002556396, 2.218050161713873, 0, 9000, 7, 6, 20.01, 0.01]
  - [91, 10, 0.9979306081563606, 2.612230173943524, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 1.2514717920935698, 2.9952172591528328, 0, 9200, 4, 6, 20, 0]
  - [93, 10, 0.9057870107752389, 2.2144142475385493, 0, 9300, 4, 6, 20, 0]
  - [94, 10, 0.5179679599164826, 1.7099639706151046, 0, 9400, 5, 6, 20, 0]
  - [95, 10, 0.6884787461340989, 2.0428750492679346, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 0.4406687412875232, 1.3497344765429595, 0, 9600, 3, 6, 20, 0]
  - [97, 10, 0.28411713502512226, 1.1280816764328832, 0, 9700, 4, 6, 20, 0]
  - [98, 10, 0.5153047101457595, 1.7597585996189986, 0, 9800, 7, 6, 20, 0]
  - [99, 10, 0.35086166856747736, 1.5449245826679332, 0, 9900, 4, 6, 20, 0]
# checksum fnv1a64 1fe40ee0a6d137d7
