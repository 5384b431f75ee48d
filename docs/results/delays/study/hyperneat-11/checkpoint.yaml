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

rng: 3828563425059015795 847388173993381192 18351947545727930696 11578923276861456234 3255442593078140510 4101630786703133763 9462678306268949888 8520874699755394846 13734073196679488065 13213510880233713057 4977365453004792239 16394208937892692837 18245312233702714358 17605080719881517810 14825506973729785364 9229301159787070998 16753598121458846889 287044762547289869 400486733294990447 9989559362570105941 15453999166418018230 17218391992243199906 10620612822898207766 15404931303741078879 10678912107077602070 11797387542458170836 1134363088181956593 2996327682526307150 3673521705492116027 16846207874728822960 12690033111879405968 12802287941688745636 1604649889714706468 17641509760853001313 5172820517917108761 1563933874542668741 13300860170936610947 15797730757492384967 6903347084377719014 5992914791742668654 7632964909261925767 6840069200814346600 8772012494497265198 17614985424436574633 7185421202518245947 186129255251984806 10795057757722862304 12681109980805094356 1883502228156283062 2835920170175057 11177662662002158448 3536527067074897557 6270419393171200152 5797411783580012445 10429382043584865189 10356001821298276895 12964574888822419539 12598300847206805371 6347175553144208640 12968510798240612376 3412709216480885380 12500698305056598125 4172418959282813653 12220747726316777117 8309691687606175807 13920130544771885541 14949295883652118141 9876414532609187291 2967841904125854039 5576194517612306778 7603882737869606891 4086746310725551163 7270126944924547131 13496674651103773638 8963138114773415836 11880270446299696199 13068909805711838581 11559086603513076838 14923771795174634037 17066714409692952858 7705646530012728619 4026799886483460571 11001109521448753703 13862847180558941219 4129796275055204768 7341530587384690201 2190726608763899436 9442077256906909928 1428039310518841251 13237698021545004268 9160542722508208313 10312151791102325704 4071210909379164135 5773932644423083235 9561963511620406156 352986624954091758 1731003330925635530 10466544129568637451 2477573271956592954 8323448930944043119 2808417857270738645 12823442488421747200 17004931343602497579 10598576623095520909 10832140472421835578 6162259269402354100 18288761461438591114 4763323541144895341 3994664291846558982 14573335230082370960 2048255534987808136 8576612574389359933 14694265524515411147 3965685483085425991 6655855196206789350 13449396230583552894 2753579904611141588 2779639549073112135 8251807337115552428 10168571416134276083 17379169771068057796 9466925871925477060 12456256973429043038 17803406305434037099 17960364359464412763 17570003322102474834 7693058947468549869 10892223813467260039 17786030195366076083 12944680901613951722 11465032861139450575 14992035907914504424 2991876098095255023 6891263042943865128 16493379025089581279 11617402363333419143 14598476616545856250 14090459314681765145 4529616054021598987 8349920313489380718 7266641741804338224 8118009184452408765 9344470168771162057 9089666772248821844 16915245407080729662 15763018628419371477 8035720773636297833 1516572987338553996 15044919660896371942 11014812745785894161 15989864665544025935 2151926445179650400 5745904510257201551 401752544907348688 3502538551690828253 6149668149370762904 6819055754567378099 10567347359734026475 17535109959006140778 11620418765826010246 15319343006682100583 10682490519401976348 2271444695721585927 11137326245765716092 1145751457257081902 3577652535756251838 4968813738148302618 1998758605733530235 11061108956081187984 1432367829886399284 9524951646143363422 12171122845808968341 1104199539332224170 13199937958252940329 2258315478608445709 3936021658410215031 7110165394853026307 4966923371792679201 11863059412883370855 5721404278259734189 2058931587531226649 4375539903358852255 17460565220078701866 14674676297579870723 9898651794767230958 14172124794494546539 2518334539421781749 8035243843555924402 14034441800772353801 10354079539521577049 17483415728739635858 3260973921940005252 1763498841090877508 7706524000214051337 10390604476493278616 11679083997293504342 12978991025767701747 16756063082780475657 3410969022860733872 6825996258033472317 7864200706468129621 12084116133437471192 11435420272333569208 575861396204297700 17267849122125061686 1187693768174094597 3352473878832731510 3219009447687244041 6493481548037382940 6006570617955266441 1910775659433377338 2420338351844037317 1266822505324915608 168239078893468412 1347699371774711056 1597716768623632265 7541140974625262231 12866255116375305201 9137108915629705637 18405063360394264075 4860960260972133731 6411863450494956453 11946812079783416454 318329012620413974 9947243831220840186 3464591874808216269 7886064191635305156 7230665962927623031 4767090134989597899 12237174707231764199 12290457274458244453 13647862546574771846 15114794262397500681 12580913441471505491 952714546207006515 3273501621042202171 4720109111324432245 13640499666410623926 6527450490116723868 13059480755358681348 3781885336370734702 16566313383164904241 18115183772072054837 15200448740542405291 10138528878407574789 11019834368581633830 6490294873223754253 18105653862702018438 6748684470497598024 11174944104894335397 4817707437394847550 4517429698944613248 9566413378474281050 7485036254900720001 11789811328216461565 12025830481308903665 4956845321418127648 78445594618980474 769687547983343665 17772233257406274349 11388644427901141407 5391410250309219131 12056219205988486288 407793691335827027 633437031228490213 11127693413184356915 7771368957674535997 9034689453110441307 8019376209387986956 5301391599368428175 6730124066332340504 4520930913727046752 15545143108898212238 5144438375592595525 5150845021467844023 11737218858345771355 10841938274633301545 9172762398983262948 17744068550102407801 10345405254618921130 8043236125922289356 10067773388946712116 14515676207140961912 4639048532371728923 12951914037374982268 2176409435921325600 10886268292440769287 13278211634109006036 11942975279870217108 5532265544138658459 9806584856128708702 8849776042919991216 4370040500357401488 12310315638670532770 12651971164403790845 8116301190095424277 17012722679044048459 11436147883808407879 6101890922585639137 3009414744213507487 18027346635525692782 12855387886773528398 9944723761473397402 13240679720754994075 9298323200862353209 3700903331230755278 3403822958758370896 10708734223072493919 6222422278634321759 6510354691271315595 12434847941704389293 13166806888982522184 26
next_genome_id: 10100
next_species_id: 38
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 11, 18], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21]]
  splits: [[0, 6, 8], [1, 5, 11], [2, 5, 9], [3, 5, 12], [3, 6, 7], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48153823513113053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.558934240417639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.792897446868809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4635460876990974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5343235063700221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6261805145598526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9440670023405144, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8615206319775364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6459725836601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3861743921926091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9864175136530461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20471573664867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.575993722740628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1258661697356167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06149942372976787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.369245700486811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30653736567804946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7985367374686186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6865815086517122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10303134876948422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7104123893473429, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.558934240417639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.007600804818285178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.893058018496451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8568869429661619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.191062125906348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0407186970367044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7201052460403912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.003987057831547958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29148275864666207, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7917785940481246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1636196466810758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6459725836601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.733453538803102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0258056455330604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25560049556940356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34493868215539325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.725855681139164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8885784972919232, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7358594816159386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7261781661598565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5680984900123487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.045272656472093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4780037976290583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1777325739844873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.199977818132324, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6787471537487004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0032649206083257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5888656377975974, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.033920303256102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9224617921326574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2300321308049902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2638239210698339, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5121329555977596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5458446891891295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14229052325243352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.181973817885036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1757509386229383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -4.185604451491279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.893058018496451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38765917223465374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7649023149256093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29788344133950856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6261805145598526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4843274699416582, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22909287952969737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2354797846365342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.575993722740628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0100732761587237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7915373205145555, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4059189518455578, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.686869757389301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9489083171994886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1064607363191326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5107720342183086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10117178833826207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4393882093138947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4240425588484151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7631517384752586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.893058018496451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3279832389662393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.139858568070579, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0503478176728174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4074697294831331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.051567341759127805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3223801912130293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4137130240422106, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3321669720667533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3691785038497465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.582417926891079, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.084288625349984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41255882676054934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.255000094656725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23813901470087068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25610777933759277, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22909287952969737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20471573664867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7495396931547567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.222214696066378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4862217296511867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3617722058034962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.358200006202214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3540890624527017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01214159411961735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5921986134690873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8450068248372037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7209834480471844, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06997701630596165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36089936758809626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20224343703988934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.58521456302625, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3803796341408423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7472923856708535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.203908975261346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04165424919411009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.1064607363191326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2044731512341222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5773139834443253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.490288007193055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0735584685678474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.672475833852729, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14984108234809757, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0023959057120277, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41884794410796733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.521787226470808, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14936738504049207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7916431885801365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5921986134690873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12988489768063816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.558934240417639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.893058018496451, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.79438078915214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6083045977147951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0908598882663343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2955283990059936, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1375480619192777, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.641017098429942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1626854286624124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19576593594779762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7627086789845707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5221714733678824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1057668510147374, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9391696448530416, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5235714756261963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6000735965986614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9347201477930736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3819807501009611, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05878297550903444, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8011711709600746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16750562353023657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5121329555977596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6390227568329214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7629218739611017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12237072468963081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7458492591569517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6363809322170895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40913509705204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6908622071703927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33166703174395706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3843910633735218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40913509705204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3333444167193131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.047191520386637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24562795234377516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7551814261816701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27220219746859786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19648561777969165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6865815086517122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0562817780437195, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3157841966839297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23467786552700803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43329730628388485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.037297758441343976, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2437546820799512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31442025938458384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1636196466810758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8351734948604471, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8568869429661619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10761028182645613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.905809914878346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4755070573994593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.191062125906348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46767648855994615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1363692103354905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6799544613077624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8319534398200537, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2971111208378276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3301828784042167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5343235063700221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6151273992838199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1801629324514007, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4440421530674588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8210514138192608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.054438896417709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.324725472784625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20218203427444714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9130940119866153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.417135411240117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2190044352345513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9678191963470291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4059189518455578, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7872672732185227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6970078238862447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6277221831755897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8560416281397846, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6987379174027749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010262846638575462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4973816716983058, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23364335770747963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7261781661598565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.547483822428973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605313554355441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4059189518455578, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8245855480620927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04654074486592119, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5235714756261963, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5846348886466475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4379975844286225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6261805145598526, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1769102071376651, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3678767472104219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.4092341783025564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.222214696066378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.523571780888056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16635441005876397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6657019834393711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3929265390296863, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2622228663492776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.416696347270629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3429668823894239, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07891120992579737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1944557721669007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7669866756302726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8466348723338776, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2237479500054171, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25779387162414813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22574864797709596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2955283990059936, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.427167882394604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21283838104387093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7485441665172479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2762249547292476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1285470175948813, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33587571500019753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40913509705204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0295290349053852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8568869429661619, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0032649206083257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4022578867715874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.191062125906348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6561630123327625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.349818609602615, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1849566097028503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2249751664856425, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3662330291764993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.333012120556307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49415930356130344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1030769453233031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2955283990059936, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8030248684461463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7166693364701592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.52513191514338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2362333505914525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3906198012110993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7261781661598565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5680984900123487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.547483822428973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4780037976290583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.628100478442568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.199977818132324, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.560570689979507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6165333669128215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16132178424112664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0923707461355299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7077140378920065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6469260603078932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2453619343115196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4862217296511867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4234458361119247, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39674972023514277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.79367032913851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7046551514015342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8384830368756424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3241620280235216, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27220219746859786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28500163440634535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8548837543209207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7304045161013992, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1636196466810758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6459725836601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3999983481346296, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9011490894348243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2112738332814166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3512935318087926, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7965814518362548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8271501361635796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1343055080243742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.031178438216315496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1626854286624124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9009543456319289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7070258925892628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9449820916832761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23672744359057418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4089094813008327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.436390297576467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5598404490792139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3906198012110993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21005443660299136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8962884584828685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5177669862435696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.547483822428973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9916340892905866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6497226027297542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.199977818132324, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47910034120573686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9662960782132686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10051775070112272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21610598171576179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9918584062829687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1380818914453705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7276135480827641, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28765376010320964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.151683303893133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8800099153311978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4780037976290583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6516467081476054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.50674372277896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4990493444585914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3906198012110993, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6575218757620518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7223264549076553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.547483822428973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.456663678831223, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.028830639694766402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0611641665391485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0477984201654005, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6695470354614748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6886450835725944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4225937049509856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27220219746859786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.461616931454483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5339697209182064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24984420001358904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0032649206083257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.875302778093437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5146139771149547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24213256241494474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3160190154126693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6124974671865224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8367455088780867, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.875302778093437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42768995137523713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0870094125484475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7366966105626884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09963206075006495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6865815086517122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31635586379235386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.794665684962126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7807321125852837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.752391499676818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7615470053093183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6358370709291221, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.89601071960912, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39057508950740005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23444154580748244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2067333538734453, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3954773636409574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6865815086517122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09276836837805308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6102118152875873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48036305710605265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40913509705204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.703730458907843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1801369421035215, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.755648527709656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2764702328536246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9876857876845431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27310613751534085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4237180124931625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2287501035362496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3321669720667533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8313911527686684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20568679286967573, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2699305189352734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5586218155128293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37175842171403944, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2132208237901042, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.018775044904250637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7482456291178851, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5498404938487955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34831271850577145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.3553315768055376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1636196466810758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4591407995330072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6459725836601335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7841970700366647, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.041612832428142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4060079409437516, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1298295372883613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14229052325243352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5598404490792139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4041824414028352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15096193545349357, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11562509805639898, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.7352435355125717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.558934240417639, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37994258236639755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7776528622688847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15699628632702417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.524567868798117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9867664414825128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1126228935986988, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3236959896519274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9737410954523034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8612738044259446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1401517190390218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07791535372391079, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4800892472735485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2306440766507094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1671407050777924, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.69531756668024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2100424527417033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4272022669993203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4818717635205152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.575993722740628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0071661080617043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6887521867208225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.982091758472255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0425253630423463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.817082626622771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3180823751097953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.7576600726969476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6412720892937784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.635867863221071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2565914739909456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3159381625864058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22909287952969737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20471573664867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.575993722740628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.222214696066378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6116133722458579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4862217296511867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1508227520580012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2592092337585532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8312875785555427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.561578018061936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0865127417032314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8187669727500637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21437793661395893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2678649030964462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3677971845372457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.189267181535539, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3177129305533495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8311589205023238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.401169764130865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0295866931218773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042573496720831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06162958662452178, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19090657924453963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4360281951253634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.578226714714971, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5121329555977596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9087480187834904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9766736853058862, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1536213217006739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14229052325243352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5598404490792139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3037485728925287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7086870258948159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5254284091397281, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5220400819228243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.455801355631888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1626854286624124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4546368097081839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6432974190029757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.136879973535578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7832864999550269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08079424278536043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4059189518455578, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22909287952969737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20471573664867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.222214696066378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27220219746859786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4862217296511867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5191866972004663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8314648199504788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6611143471118834, enabled: true}
species:
  - id: 0
    best_fitness: 0.27145863207889986
    last_improved: 70
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9961
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9600737110800517, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.534785281411507, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.3974729838971287, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.176504349695188, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1355514258743055, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.38202808994111603, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8990533146693112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5605538445332412, enabled: true}
  - id: 36
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10009]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.4179356562912178, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.637316544266713, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6852507229459368, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22101254076262727, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.15828331955026884, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6686255917175548, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3585910903066451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9726886409873428, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.23347468734826665, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6419662860717708, enabled: true}
champion:
  fitness: 0.27145863207889986
  generation: 70
  genome:
    id: 7029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
history:
  - [0, 1.6907363492156052e-141, 1.6907363492156052e-143, 1.6822614269290393e-142, 0, 64, 1, 6, 10, 0]
  - [1, 8.59612906057841e-12, 8.596129060579087e-14, 8.553040423022649e-13, 0, 128, 1, 6, 10, 0]
  - [2, 8.59612906057841e-12, 8.59612906057841e-14, 8.553040423022666e-13, 0, 200, 1, 6, 10, 0]
  - [3, 1.4719909955123973e-07, 1.4720769568030032e-09, 1.4646116866225762e-08, 0, 340, 1, 6, 10, 0]
  - [4, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 400, 1, 6, 10, 0]
  - [5, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 500, 1, 6, 10, 0]
  - [6, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 600, 1, 6, 10, 0]
  - [7, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 700, 1, 6, 10, 0]
  - [8, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 800, 1, 6, 10, 0]
  - [9, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 900, 1, 6, 10, 0]
  - [10, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1000, 1, 6, 10, 0]
  - [11, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1200, 1, 6, 10, 0]
  - [13, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1300, 1, 6, 10, 0]
  - [14, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1400, 2, 6, 10.01, 0.01]
  - [15, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1500, 1, 6, 10, 0]
  - [16, 1.4719909955123973e-07, 1.4719909955123974e-09, 1.4646125480688975e-08, 0, 1600, 1, 6, 10, 0]
  - [17, 0.0006252150377478516, 6.253622368474029e-06, 6.220796458821609e-05, 0, 1787, 1, 6, 10, 0]
  - [18, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 1800, 1, 6, 10, 0]
  - [19, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 1900, 1, 6, 10, 0]
  - [20, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2000, 1, 6, 10, 0]
  - [21, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2100, 1, 6, 10, 0]
  - [22, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2200, 1, 6, 10, 0]
  - [23, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2300, 2, 6, 10, 0]
  - [24, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2400, 1, 6, 10, 0]
  - [25, 0.0006252150377478516, 6.253596025387224e-06, 6.220796717464367e-05, 0, 2500, 1, 6, 10, 0]
  - [26, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2600, 1, 6, 10, 0]
  - [27, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2700, 2, 6, 10, 0]
  - [28, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2800, 3, 6, 10, 0]
  - [29, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 2900, 5, 6, 10, 0]
  - [30, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3000, 1, 6, 10, 0]
  - [31, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3100, 2, 6, 10, 0]
  - [32, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3200, 2, 6, 10, 0]
  - [33, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3300, 1, 6, 10.01, 0.01]
  - [34, 0.0006252150377478516, 1.2504300754957034e-05, 8.75301052846991e-05, 0, 3400, 1, 6, 10, 0]
  - [35, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3500, 2, 6, 10, 0]
  - [36, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3600, 1, 6, 10, 0]
  - [37, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3700, 1, 6, 10, 0]
  - [38, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3800, 1, 6, 10, 0]
  - [39, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 3900, 1, 6, 10, 0]
  - [40, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4000, 2, 6, 10.01, 0.01]
  - [41, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4100, 3, 6, 10, 0]
  - [42, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4200, 1, 6, 10, 0]
  - [43, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4300, 2, 6, 10, 0]
  - [44, 0.0006252150377478516, 6.252158426034391e-06, 6.220810999606671e-05, 0, 4400, 1, 6, 10, 0]
  - [45, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4500, 1, 6, 10, 0]
  - [46, 0.0006252150377478516, 6.252150377526169e-06, 6.220811080492041e-05, 0, 4600, 2, 6, 10, 0]
  - [47, 0.0006252150377478516, 6.252150377478588e-06, 6.220811080492529e-05, 0, 4700, 1, 6, 10, 0]
  - [48, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4800, 2, 6, 10, 0]
  - [49, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 4900, 3, 6, 10, 0]
  - [50, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5000, 1, 6, 10, 0]
  - [51, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5100, 1, 6, 10, 0]
  - [52, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5200, 2, 6, 10.01, 0.01]
  - [53, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5300, 3, 6, 10, 0]
  - [54, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5400, 3, 6, 10, 0]
  - [55, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5500, 2, 6, 10, 0]
  - [56, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5600, 1, 6, 10.01, 0.01]
  - [57, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5700, 2, 6, 10, 0]
  - [58, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5800, 2, 6, 10, 0]
  - [59, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 5900, 1, 6, 10, 0]
  - [60, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6000, 2, 6, 10, 0]
  - [61, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6100, 1, 6, 10, 0]
  - [62, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6200, 1, 6, 10, 0]
  - [63, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6300, 1, 6, 10, 0]
  - [64, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6400, 1, 6, 10, 0]
  - [65, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6500, 1, 6, 10, 0]
  - [66, 0.0006252150377478516, 6.25215037747885e-06, 6.220811080492525e-05, 0, 6600, 2, 6, 10.01, 0.01]
  - [67, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6700, 1, 6, 10, 0]
  - [68, 0.0006252150377478516, 6.252150377478517e-06, 6.220811080492532e-05, 0, 6800, 1, 6, 10, 0]
  - [69, 0.0006252150377478516, 6.252150505214618e-06, 6.220811079208727e-05, 0, 6900, 1, 6, 10, 0]
  - [70, 0.27145863207889986, 0.0027208384711664775, 0.02700923612866026, 0, 7029, 2, 6, 10, 0]
  - [71, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7100, 1, 6, 10, 0]
  - [72, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7200, 2, 6, 10, 0]
  - [73, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7300, 3, 6, 10, 0]
  - [74, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7400, 1, 6, 10, 0]
  - [75, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7500, 1, 6, 10, 0]
  - [76, 0.27145863207889986, 0.0027145863254628465, 0.02700979286079551, 0, 7600, 2, 6, 10, 0]
  - [77, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7700, 2, 6, 10, 0]
  - [78, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7800, 4, 6, 10, 0]
  - [79, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 7900, 2, 6, 10, 0]
  - [80, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8000, 2, 6, 10, 0]
  - [81, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8100, 2, 6, 10, 0]
  - [82, 0.27145863207889986, 0.0027145863207889993, 0.027009792861265366, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8300, 1, 6, 10, 0]
  - [84, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8400, 1, 6, 10, 0]
  - [85, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8500, 2, 6, 10, 0]
  - [86, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8600, 1, 6, 10, 0]
  - [87, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8700, 1, 6, 10, 0]
  - [88, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8800, 1, 6, 10, 0]
  - [89, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 8900, 1, 6, 10, 0]
  - [90, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9000, 2, 6, 10, 0]
  - [91, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9100, 1, 6, 10, 0]
  - [92, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9200, 2, 6, 10, 0]
  - [93, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9300, 1, 6, 10, 0]
  - [94, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9400, 1, 6, 10.01, 0.01]
  - [95, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9500, 1, 6, 10, 0]
  - [96, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9600, 3, 6, 10, 0]
  - [97, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9700, 2, 6, 10, 0]
  - [98, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9800, 2, 6, 10, 0]
  - [99, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 9900, 3, 6, 10, 0]
# checksum fnv1a64 9705d1eb37dbda13
