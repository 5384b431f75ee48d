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

rng: 15849603944979057150 14064091956397738875 7746311651300822701 15899483711300558263 12762816634978222451 3548990670390230162 5621948788926568475 2686103682149461895 9974252034310336369 7107692529968394669 13756355053721529953 5054538609435220467 16395828409583513434 10085905717053898601 17013150887009395657 11529955267855469120 6908983460617114283 393580215585025594 17083644869524445960 4038259315987988946 16467975789361925560 4635628316034215022 1736917187697520012 12360721389797752760 642960015858290390 16368335420751356906 11328443240890328088 4501949204457205824 3049773007083545637 691792029611021269 6153636628540644113 16926836802550757453 5731034813585697563 10515397301108397394 16995337249446381455 4189549489609278634 15463358693090805872 14042574280766173959 15599991208840688415 6270321447307146322 12645073328923953927 8630888270970901261 10810377190727626897 4413675715613381507 2671685612861219471 15708865586919843214 4546302591887498947 17978108515484156972 12511844977324804815 2329099626335290035 17241420442195037357 1771599933098478642 4594512496088449159 16214436765700625680 7127843708849315863 9759978249034162912 12680858621931973913 5602698590708972038 3320245267376900801 6122576991390290415 15367707998936190494 5869497876650071956 9149879298873154974 6139642532095365042 3697317013504023126 439905696956583237 13943343880510865523 8286787894651974559 855504990893900245 3971280524935517144 12113722395691804458 18165686467911768292 12167577562638339269 350154305479338816 471313287043251825 15166654171155938062 13928141409439031072 10539357724435527251 9476431283002701763 5259796590418018746 15146471573662846210 9342104163471383819 5467216708411267873 11044122015703944305 5820434326646667154 3762374054915609594 11492671620428793197 18318393729150616083 11951778388047048932 1232455567595149310 244142056669672463 14521645312665513933 1262871891751887927 10087801018490195791 6040329668788518807 15451739090908888682 15942243459135628878 1614350578511597026 10187467273648489407 6902110420925720149 12945752845504264959 4219099294295878088 10491671536601327567 9269309281774800577 818175984018066889 475541065937949884 1971379278902303151 6007220250838035625 3034416508276241571 17196388039814275262 8378395412593997522 7659493102468874726 2085698322797752604 14534116665756184546 5129840155408873543 18114295178257249773 14069042088449240057 15044578999738968846 1897072417955384788 15947922309057072367 13872386192710289379 5438143614961207976 14420758920208021945 12631948326442461085 7341281083817242466 4403493299977246231 5021615422942106345 5659329188641205650 6833081896788972908 2085533011737491729 15691430155248278376 17129658117420284996 3260104211149759523 3742141784679201584 10584835722142199359 1974358025805623666 5351005200751433499 4007396860785336351 18284689174861976418 7802169573887544098 4638513147981643384 9595981980552056828 11359567848125525546 9593161174811316248 12381124248537770408 8098217795606176613 4095186151660566422 10697564403159032707 1977604640689379786 17438165332957246953 14636121335644361747 6201084099677096922 15713428473214648415 18073325425740202061 6959005005380462543 16361616461234823093 11241929967254265851 17084507456606519901 10480061328851238948 1453328955496125671 8738268300603389636 15485493759692066583 10728271220032809680 11111833041469596493 182914239969882919 7401652399675543812 10848487104810453654 7991235486781865213 6276687024085637533 6287895744788007869 8066368665200293382 11764107806349850155 9092806116326952893 7668170089557426697 13292039469353973677 11637131459170697793 2311704003964632002 15958325376339192322 10088550592089418568 8457944234409024454 3341983278099275895 18206435650822965271 4369323359694327854 8532352830652525150 8002800219036225368 5648797038914431114 16323166366331567378 6436576835160007844 9312290566784387986 8368470355385970558 2996699914125391670 7870948674791082673 3344189744670406362 991035969964815436 6757248995452133162 12822773708559505428 11148871905539054401 2352025964060992155 8406974865268334470 1634409591558619468 17458278313525302129 7403883931165472921 15731382032740671631 14283674008155811622 9345844824180180239 6547301664508648757 7511151681144878815 13162904216360749612 16972196019578650153 8660557084316447340 8827947900307359845 1358472601550977736 14454137814695396615 15957710929978021543 14123294023840225910 8355006978645706734 4032132080101257690 2084310865231086329 12773290304514817536 13915412154992247322 10308542433332103492 4867648738664463658 15775031326736846555 6100540220676340257 14203077602378119948 16208550654782586005 15974388649557694438 15649284180223062903 13015914768698839294 9120188448789462153 5448724171731849269 12700177932171610261 6173731068689460568 11461471761330115529 7689573083485363363 12789803090508621087 13930820997257899639 9555165226811124438 7566442159501983344 1850750060101328446 323294989146285222 5662706330698949246 17417793387167383952 8859947793556439309 13390828828223197358 9735160182765770405 1825322232603871965 13009717747081696244 5128809662140300921 16521223168903463935 5231600017652157358 11680416034346642123 16053906637299601510 1781118100463342317 17597480622818068057 614865349691061868 752550580918439632 7222420980563594691 15838185050363570841 14750612936745625666 14108041039401504089 12842561935644105541 9828920472029237477 16617756066646562743 9293119729100732544 4133802361937047869 11640222050986551879 10753888372138470994 11908730344464183063 9563295718806853484 11960796772079942958 514405792650130941 17874827494521811884 2919716230742555153 18398115337044417409 7788981667361802975 13913423307113238081 3380193840709301833 16339154782943874037 4049747727569025413 12456600720618012273 16167266641281259810 14392823677675604491 7326739502266052547 5883077757656160878 3270768072955651164 11143889605600630943 8037496330076873594 8752581915071047116 11132604039747321571 12739513200851571964 8977197153794909416 14885740685908431983 18237737110076856060 3629506169475958594 17351687045513770286 12138452266261230717 5926942436967914 2297859605902443573 7280801731982178726 6446207192684622960 14680167042178276131 4015765835923815827 9130190566359981397 4238609489936293662 8715944926898595114 9842884769729347083 3416484691844223429 732873098826688801 14952524658217147470 9931074878205554354 13976445893870123850 114
next_genome_id: 10000
next_species_id: 161
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 15, 32], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 14, 30], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [4, 16, 34], [9, 8, 21], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 7, 29], [14, 6, 31], [15, 6, 33], [16, 8, 35]]
  splits: [[0, 6, 15], [1, 5, 11], [1, 7, 13], [1, 8, 9], [3, 6, 14], [3, 7, 12], [4, 6, 10], [4, 8, 16]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.003702709525233272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6982249378032095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26890205344553697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7629329196745376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1251544263269042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.114792406574823, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05046319645004105, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4157778319103928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6349305377270507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9302254479184409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4092194796787623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5354472829461887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03503896226475983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2656550883996729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6904776736066491, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.011235102437575306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0107691788151227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.819362019793053, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2727909845887653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7917379557412163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7685518137872397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.530187163804183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16781862299693318, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4044013051990696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.584033339524541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0496142255920304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4504217847599351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9421235512655894, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5999573939412364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.351108947667122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.512974801908328, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9688860714981202, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5750725424818057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4020904802617258, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2578728982698159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4803736381402122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.413413825962102, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1988001084681627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7406910867708767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1199305933292703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.055904505366977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4479363559424567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7814087283074356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5254780587169298, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5343409577881237, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7439779052696582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45547157934810206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38966557477048896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.0940231040747515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.001709597058168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4644377936344863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44626787453513966, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.035774929430944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2162670251745145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6708747044784332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4055144537744453, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9274726384432666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2118298446824314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05541865091043191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5658407217786197, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6338336204282126, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1312165143311852, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7214040190057471, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43664177847817, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6863957185615917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.602793887916306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.093836249093649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0915526659612351, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.858962882831755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.11794217689565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.036025456194809125, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9188420500205585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6821493637209617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6609638765436342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02359404713954638, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.315090710717141, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6530456269037805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7820303403686477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39124806448283994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9547951863367969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3506698360280887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9829484553718906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2580306334922253, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4854994978085764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10513398374782801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4475280431105907, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24598083068918872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6038238448510576, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7761648545016886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9228922088984495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097320197400352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.680275304719774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7151575916409605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7047531390848657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5646204646795407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8061735439707856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9897625541166624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3278641187683908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3842192679826414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 7.244950713945018, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5477885153382351, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1123961607622377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7737308282806152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6435410393888605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4082150186590234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.045928112175831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8702131747903012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1629831369315834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.464938917403706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36031851293290795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.559066676365947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6634244190738399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4474326878933406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8540031152755118, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6942822100994045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3288270320437303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19220529277791487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8492727200712799, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.494000860360514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.043904644005071214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070921888043832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.030156290688018506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1039399900268099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1717863058862297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01294893409021669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6610030083744958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2937549913647036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6679017001260383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5170288422216932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42879624228916396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.42710639026607367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.839609291371631, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03082286570208853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1899193013234286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4082150186590234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.819784569256853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7031930479420034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9723700558925625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2861266549116088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1629831369315834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35363768554407227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.199031227922442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6361503247726352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03082286570208853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2090522389920848, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5942094486340527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.417895306108162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5423173460531125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3768624253273396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6223278265618448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1654119335369377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.364358736288621, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22009183238932378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8328094137903289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3768624253273396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.372953689350273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0501802812853707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.073023289680025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6631907863518884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8988600680215157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.875503033952931, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.341113379517672, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9070921888043832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6149867491413163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5102598665457236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8540031152755118, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8094720580778332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.965313456641539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6149867491413163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1629831369315834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.512766909668011, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11295056588495217, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6907608883395383, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5112351919584572, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.877430284914092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5437571705194388, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2277776288406062, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7202538349743036, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8540031152755118, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1888856374360217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0550635242964839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3768051925421536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.487788165587773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5405421985471892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8383040185948158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587845236022138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.6288109135220803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6003150235669996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.157307907544254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8699060536476044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.65432571397868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3287797797072054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8940367442845802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5305417661284706, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2908667618055639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5538755059268308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.548690419008757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.895976507584445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3944869086259093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12387044194641646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5326604393616579, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.487788165587773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4883862272269963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.7725946342913774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2446535178131746, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2607365960840524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2908667618055639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6073603483944242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8575796510735483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3768624253273396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2817824400599, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.35378979863162924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1654119335369377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.60865849340473, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38371685147960544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3707302592323767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8891233238340939, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5973321314973045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7052878221925816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1629831369315834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.022177605004669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07679435917389499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36031851293290795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9729237107565272, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9146166527615693, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19779745994108439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44861894311295986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8563176917698433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3944869086259093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.341328790545774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.441350035471857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587845236022138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2908667618055639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8667899494697244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9276275176928905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9137196084165153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3659588739157313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1673339510823104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5897855786731642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.05862577468692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8052588939500713, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8133878515627624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6491381891352717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.530494294867126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5258690059265954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587845236022138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6361503247726352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1991106590089256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.900827332993089, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4231308531818839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7989841294857234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9723700558925625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7545291101738103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2937549913647036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4173922056407913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7570272586318707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6361503247726352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9450315870197614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1991106590089256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1993944153811103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33136522482465236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2770965743702519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6948375101317305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.487788165587773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9014123671199016, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7915790864819541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36031851293290795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.117994803033004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6003150235669996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6345883834325137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2476246978827734, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8043795818653203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9080035729838007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4714068217545506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.783888203550604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9723700558925625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2937549913647036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6978046911406078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5170288422216932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.187668421574965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6361503247726352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9266746948448863, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02647487397832382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03082286570208853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6813581774427258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8133878515627624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1220904212298684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.783888203550604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6079593125220352, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8115404866841922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.487788165587773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7768448901323648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5312516504103592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.5205100836442607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0860780710315054, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0948387238248098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7694107266197423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2330881987713786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.070839352746527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8181725636695867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8192041770447553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6149867491413163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5859830396456894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9803545607711515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.306641749535663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9150009450601815, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3253342676588866, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0587845236022138, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.927008974029641, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5406633366627258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7501578955105148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8540031152755118, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1552328749981244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.144150489506453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6149867491413163, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8527041488933916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.758961445677643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12244953892942706, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.304416051621321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.072525089299253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.25318372794232347, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3480485180540874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5307943154758727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.487788165587773, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42879624228916396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5782153939396224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6003150235669996, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8211167627963235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6925831613336877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8133878515627624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9080035729838007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.780924378871203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.783888203550604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9723700558925625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2937549913647036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6679017001260383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.673190948346769, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5170288422216932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1473433050779147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.417966542046308, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.502083290243873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7268125888273405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.471094247115871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.830048731284778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03082286570208853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.868205072989512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8082823946264456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.354238654210166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21657671555429592, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42879624228916396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0011918429547593, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05016108206358205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28419141008102233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9150790312371777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240947658528258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4258193981114802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2397786667130717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.233594144794683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0482304713036479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7398832824383341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.408870896446634, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42879624228916396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2999922421778733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5780580840772183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2131472215363865, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.34179294577576114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09132776979532947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6571881831406483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5999764252689552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1650166475198525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3309618682502449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9655615669670943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5228028783690393, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2332715704213086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.413173131887982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14979604364266041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6576718642015855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8497868926699363, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8622221831296601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0031164107175521982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.828324473684815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8497868926699363, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8661269238817761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3572615398820713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4302483360876433, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6966635309765894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07030038524489635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2434511646357587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.619762177651086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22990256010250248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.868856181610431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9271750090870632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.206257404009486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.304377592089467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14279626121611888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6574152329314396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8497868926699363, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0120799593817194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23487867357967468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.897389097813382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5651194520355562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.92715053856023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15591941665595577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2418521473164255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8130192228082223, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32480183795785766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.344871893409579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8212533088331861, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11221801886861084, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1131817919531115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7224693152776951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4175084361874015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2183722764211193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.465424098590745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6475099320274231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.916019438651556, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26049583478306826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1393323299775862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.662901960874819, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.5993873776277843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6841338822604379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8497868926699363, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06490064633740321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4531083095503645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6664074909148716, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3670501864907469, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3778219242831923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3733042228609995, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1586845612097372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6897114616182518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0729522776191123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13808232003109033, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8497868926699363, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7241921427996727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3447914369828294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19517383832410112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.703876151839978, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5833598491085779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3049584767287211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9113109702986821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6875412158933951, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7981571736501569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.287393302481743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5081217375903924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5662336075190291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.177761688988325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4068635779939003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5181724667300072, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.054024704199116, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2331511911547054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.467011473335951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5737538169673848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7230009242947424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0775439623701333, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0286815557408437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.736160043658704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23010714184794265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2154405724577137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.071722729943012, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.35597893874057, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4142631174694085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3876034048427752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.368028364407134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.434147724548553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3141393223600488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2824230298727373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4041654781011341, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4710627131490631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5708578652546608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.7427232440629377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5237263185080645, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.168650257656425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.995573431392807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6258368415862106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07086041161268952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04426072319885241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7233483135970086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.265994018829388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1602783227196687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0470255425374963, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40230430226161285, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8539521656518114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.262858939267757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.02904643350665781, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1700672680834105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10781865193063733, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7072172237799509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7111847700301177, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6035735262945265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.116163807346414, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0080012047555753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01978292586274491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.275615235131001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7538006961245404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025598832974004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0880718747429117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6024384592472518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9178942360634945, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5183654147825012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4367303330586414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6822765807280367, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7886189249236517, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.713631465358599, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7920119829288503, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8811742533018738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05788452091403301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7441452934799866, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.347551800684372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7017695230148855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1264223111488073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3585229176924236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45750012920446403, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46077090726632974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8259972966234599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6049718744610905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43846837080373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3528953153665442, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8567849714826371, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8072439761730668, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517839817270377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7938354091176861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6010381033369057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39224937196278487, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.0240084111399144, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1549066808458877, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18866005887785664, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9754542453322699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.31179163692326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053363242167679514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47769171140771816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08254655610954846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8357568840173358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.039347849043468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1732823218002992, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5635186057301573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1716870503939327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0150751927724917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2674958137603862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1627754592662862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7021457688478167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2447011356005895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0236342922314687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3285915119365508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4650702068376338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7447499901124051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8658777803644239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17258111997645187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592395328383395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.198267088643404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5058701676334172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3285915119365508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023988962669465708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8460099998956181, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8230411848104169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.488779171035455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.175415962874796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3392517153791543, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7022114857111785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2988747777707377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.849367423620329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2485566902493777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9667524331188126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8514151127639416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4516450583419453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6645801768662567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.515400104066363, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.718254312827998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08130187579653436, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8801968381130248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2160265303413893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3341463525085116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.1499079429355215, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354180202602481, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.952198015064372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.84265683770705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33874715911401226, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0150751927724917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2906625729745282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.245547371362677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592395328383395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7021457688478167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4693357004156087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0236342922314687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7458855806233837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37971614924592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.0742036246953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.952198015064372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4650702068376338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8086630001221067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7755234839684895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0150751927724917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2906625729745282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2674958137603862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6050602141846033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.14463944530987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7021457688478167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2447011356005895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0236342922314687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3285915119365508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11775428094484874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4650702068376338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7447499901124051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7984448337662984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2906625729745282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.670746463853928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9727604590582517, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.022193798218357902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.198267088643404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.098513688896859, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3257108889304052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2746327475632393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3971755545489235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.952198015064372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43872442721730276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.801947390315111, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0223370502787184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31363833419519305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6050602141846033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2447011356005895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.097440416650202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7447499901124051, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7235694869942018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0611168858273676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2906625729745282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3583844480195806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8592395328383395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1820895490579108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3733020844617854, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0643974389706052, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22957492055209272, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0236342922314687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31840440036016726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.846353501881784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.928592388658812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5813580859448255, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1506580927142953, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25660905249137217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4460585798464398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13761468459212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20209058828400717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.819549779429153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12128838860079924, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7469534184170374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9377365002883497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6066835470284224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0417325045222328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7573554749394558, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 0.9927881536035146, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9941576265776808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4460585798464398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6917585034405909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361158473228018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20209058828400717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.2489103349023933, enabled: false}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.691729724623188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4758962266804387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.161234912960329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9918194393386233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2562812083988767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1.321992350272865, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 0.955464892997243, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8803075886251255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7750088426069008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33599738964849946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8774772447202066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5686782877304986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6367590348731066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.642183292222031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5525340184892926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.866746916788194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7250916850481135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3757800175233132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.7641445329416386, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.3062300741018302, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29294661194970995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4557019513182985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0469639689105439, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.93190881508247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5948630239022061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4687959166962643, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9945895090704526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4361780551403205, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0739077257736063, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 0.6075499358101937, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.1734198168136885, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7162940007516247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7017341365110146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9897194695801315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.582144597942204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7546913709966714, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9549819236305845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5522456198592578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.026971348806989, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17123104883225565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7945036483407586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34838945676381716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7373691111699308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8057749964164598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0417325045222328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8812256485140615, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1.0189771890511803, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.6633713535850578, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 15, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29294661194970995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9506174908484308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4557019513182985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8314083600666048, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.472417129996457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6388342432267082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.602125630026917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.031106697453142956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.390591048651066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.3739632215274655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8889983849015226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3134282646145397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9945895090704526, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1794171012455956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6458191362788177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5072688685024005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4220563468421235, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.949647179532178, enabled: true}
      - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
      - {innovation: 33, source: 15, target: 6, weight: 1.6518313986629778, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1632397926887377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2062214750723175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6829693282938565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8329069621453495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4391596297068703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.101514288257569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5980576432095897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11364138683253885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3081653282058451, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.461011925072775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.632534820155844, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4108349589670441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4361593378241133, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.691722480380341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5076684544470944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.022939235164418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0286886532273902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9415936817817954, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4653429862466765, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6963964196049686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9388719601080879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.204533612388693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4937877358382543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0496480412438656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0615473563836495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.558741049547694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23934747125635458, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3255448022158824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9805185748902459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7949639907343966, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8506795339343918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7941521708543418, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2005285281618966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8118335312679608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.464433281911902, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2100279652608594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.746450079845168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3246604009270449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0174417652246075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.010086117372489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2694697605176035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3518727203450867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3505099050479754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35375587485375826, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7971869036533112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1063239459933452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.449648807227941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1652781076132612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9602530952241066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8866883337774467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.694567885332732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2875725256106458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34833625062871876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.076315225416195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0202498047440693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22235326808798728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.135436667815847, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7552252641120021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1738099572466978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3821854825049715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14554543683293464, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0046677469670326, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4129504411359057, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5262310860530368, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6485456497744253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.265723498752025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8634558282531519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2033659669843857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.714223482444261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20736134729310562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2364834818634547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5819309097863199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.386898348309522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.438235296366532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8083768223854453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39866320055791216, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4083668395002509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3460252704588317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6987522946372704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6275854247548609, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1203799992655177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.486885225044923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14394232522231143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2631418918996506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8042362039460134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3198611461587975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3470382709771935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9989067148261954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9145873388618492, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.197485981352735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.536416372691756, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5060293189721194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6145055556420678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.43012014177672714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2011635140653378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18223136529530382, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.653108394773329, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 15
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9914, 9915, 9916]
    representative:
      id: 9811
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6067948087983271, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.600461561002542, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.343988164516258, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.284997857555376, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7925727346240052, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.37614562809439644, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.027365029070270885, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 7.534388360475023, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1794526873121565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.393735431737182, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5456934030148692, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3548857003408223, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1239179808475135, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.568790783347702, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1169638910801014, enabled: true}
  - id: 95
    best_fitness: 10
    last_improved: 89
    created: 57
    members: [9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943]
    representative:
      id: 9835
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8527166894327916, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.48392032200246815, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.609939232173193, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.218734999034159, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7628925586722575, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06764098180888929, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3858669938338908, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.623861797001187, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3885972868284178, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3500739378188402, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6009029222670259, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.146610447552844, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.364797763693813, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.508692624752779, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.004298951307311283, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4719515146128237, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 96
    created: 64
    members: [9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9965, 9966, 9988, 9989, 9992, 9994, 9995, 9997]
    representative:
      id: 9845
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.462221094287633, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5995724478024926, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7562048074946003, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9122213299488511, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.551175858218528, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4769233371783309, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5344447237256835, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8823581253787567, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2525174342274474, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8633902553940036, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.5418002821125636, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.3634880714945568, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.5840222661918522, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.081729617877826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.838702710034757, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9370684125239964, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.34966518934234414, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 87
    created: 70
    members: [9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979]
    representative:
      id: 9863
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.3645777853498604, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7722034347790718, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.2094997922975328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7352445315810368, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.331330491605685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4344586798951204, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8637007293886907, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4061352656310607, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5725356739920586, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 4.33626222600513, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3158154420576331, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7107729120265998, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.5865116935071604, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8132753174219858, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.0102072170517884, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3285915119365508, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5539609215553698, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.795485662258883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.649094512128785, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6838691562033457, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 85
    created: 76
    members: [9980, 9981, 9982, 9983, 9984, 9985, 9986]
    representative:
      id: 9879
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
        - {id: 15, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.29294661194970995, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5196062007252074, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2898740895323422, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.33599738964849946, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9388616268066463, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.774737517956415, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5843724068960685, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.25989031621897674, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.004723722812422, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.473317111251242, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2685040871614499, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.0703310114935545, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.02585502750800439, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9945895090704526, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9502229021319166, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.34418899700344996, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.545831795606972, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2175439813427964, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0417325045222328, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.949647179532178, enabled: true}
        - {innovation: 32, source: 0, target: 15, weight: 1, enabled: true}
        - {innovation: 33, source: 15, target: 6, weight: -0.11923863860567563, enabled: true}
  - id: 156
    best_fitness: 1.5243727691780295e-08
    last_improved: 98
    created: 98
    members: [9913]
    representative:
      id: 9804
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.1820071852972584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.043574385879169, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.21026045529809867, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.040179943900781, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.1400103835875046, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4760587061438588, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.041807861624642506, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.46841995982292833, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.19457804311217042, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5130983021122513, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1338686413751897, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4422243888967612, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4184868415497434, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.124107903784575, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.15422259766388136, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8768891174426376, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5180145943081265, enabled: true}
  - id: 157
    best_fitness: 1.501252989770199
    last_improved: 98
    created: 98
    members: [9987, 9990, 9991, 9993, 9996, 9998, 9999]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.42737185681066703, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6274072825635892, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.659329610463492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.792291926831186, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0647530510226542, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.430985439842154, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9526434469839313, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1117156177006005, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.09895371220073879, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.224699969072036, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5723866888028715, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2145370691048845, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3222130133091685, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0988113346361807, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16115393493242997, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5531066629635406, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.1916203885403558, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.7270747838533334, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9912]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.45956045865401335, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9188420500205585, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7350717672245848, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6821493637209617, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7841390587882917, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.553299502511375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9117857872805835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6609638765436342, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.575867570146377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 7.027226075017542, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2618180653680833, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0875871717876822, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4541367716463716, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.856932488695885, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5383140458281627, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5426504352172337, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5518902315486605, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.02359404713954638, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7318981728668724, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.040395197460187, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9930]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.38803542921473866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8203264232553606, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8891233238340939, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.7846819017511986, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.831190734683341, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.03715827309148, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5973321314973045, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7052878221925816, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1629831369315834, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.022177605004669, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.07679435917389499, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26935920818309106, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.36031851293290795, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.263452221988197, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.4311449537302643, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9729237107565272, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.8115646396822647, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.075591270860002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.7629207008092349, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9146166527615693, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9962]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.7477146575611784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5786209313333175, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4710627131490631, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9312648499034094, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.294017920601021, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7659857628902158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.5708578652546608, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.366201075040972, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.823759649414003, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.7427232440629377, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.462738190139967, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5237263185080645, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.168650257656425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9837384920446869, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.995573431392807, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6929072530434415, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.49372141835209693, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7467321664884211, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5050046449937806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2698717057476172, enabled: true}
champion:
  fitness: 10
  generation: 15
  genome:
    id: 1551
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3000079933066502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.771313983976054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9150524966587318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1056869023228448, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8034239804576662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9043276620015945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5565782697731406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26466256740385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6302344242490925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3541826757472837, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03312529660786727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3789117073207657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.516583322302835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6551806649179304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6318484406366378, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8986862363727979, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.532712693413483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7636684679146512, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7758731743781526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2917166020581725, enabled: true}
history:
  - [0, 0.05378098302763967, 0.0007863593947814405, 0.0055573650489358015, 0, 51, 3, 6, 20, 0]
  - [1, 0.511042514877712, 0.008324367064513793, 0.05320018135573016, 0, 124, 6, 6, 20, 0]
  - [2, 1.0698121284582507, 0.027019340338659478, 0.13780030064861726, 0, 256, 3, 6, 20, 0]
  - [3, 1.0698121284582507, 0.033176312482489735, 0.15875617460555716, 0, 300, 7, 6, 20, 0]
  - [4, 1.0698121284582507, 0.025162865203725224, 0.13054519936497763, 0, 400, 5, 6, 20, 0]
  - [5, 6.416917574814377, 0.09254630184312262, 0.6501754757336967, 0, 501, 3, 6, 20, 0]
  - [6, 6.416917574814377, 0.2129169289833425, 0.8347087469661297, 0, 600, 2, 6, 20, 0]
  - [7, 6.416917574814377, 0.17230295206483984, 0.777164165730738, 0, 700, 2, 6, 20, 0]
  - [8, 6.416917574814377, 0.22058968677664997, 0.9356152447081754, 0, 800, 3, 6, 20, 0]
  - [9, 6.416917574814377, 0.18449316942978572, 0.9324538593133133, 0, 900, 5, 6, 20, 0]
  - [10, 6.416917574814377, 0.1837900643526962, 0.7874239998194784, 0, 1000, 4, 6, 20.01, 0.01]
  - [11, 6.416917574814377, 0.20013513647233372, 0.8114744793029395, 0, 1100, 5, 6, 20.03, 0.1]
  - [12, 8.024196514212713, 0.6886614502486679, 1.578831943716417, 0, 1250, 9, 6, 20.07, 0.06]
  - [13, 8.213962425691651, 0.8460737883170689, 1.6926331470047875, 0, 1340, 6, 6, 20.05, 0.03]
  - [14, 8.483033559696128, 0.47632893952746985, 1.4780127389037265, 0, 1483, 4, 6, 20.01, 0.01]
  - [15, 10, 0.9942193888101073, 2.337192365659756, 0, 1551, 5, 6, 20, 0]
  - [16, 10, 1.1622446633303967, 2.35515984800923, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.9104396127839567, 2.3272069542721985, 0, 1700, 2, 6, 20, 0]
  - [18, 10, 0.8100490158404426, 2.0110061000828567, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.0341845570937402, 2.067560351039467, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.0661491928224354, 2.001781796622481, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1155735005840421, 2.1806987395554316, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 1.1831210867320765, 2.416925472374797, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.3713645206864218, 2.584842676248483, 0, 2340, 5, 6, 20, 0]
  - [24, 10, 1.5334851074682034, 2.8407233845531388, 0, 2454, 5, 6, 20.01, 0.01]
  - [25, 10, 0.944740363604556, 2.2015788195065653, 0, 2549, 4, 6, 20, 0]
  - [26, 10, 1.2305202661378036, 2.3209916332834863, 0, 2661, 6, 6, 20, 0]
  - [27, 10, 1.1713618508504107, 2.441635523918955, 0, 2761, 5, 6, 20, 0]
  - [28, 10, 1.2925717274300328, 2.6547948442171307, 0, 2800, 5, 6, 20, 0]
  - [29, 10, 1.0332035307517737, 2.1825728276051652, 0, 2900, 10, 6, 20, 0]
  - [30, 10, 1.759552559671227, 2.7703597193744347, 0, 3011, 9, 6, 20, 0]
  - [31, 10, 1.8904421914333096, 3.195514554381663, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.4617829159178424, 2.8728832199195815, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.1164657050694946, 2.6024973400561158, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 1.3181817636759257, 2.7876403159179346, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.1652663653279234, 2.5676003808204264, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.2941004365190683, 2.572087848595561, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 1.0159788086296764, 2.2577754076163608, 0, 3700, 7, 6, 20.01, 0.01]
  - [38, 10, 1.0807264715880676, 2.3463928181737947, 0, 3800, 5, 6, 20, 0]
  - [39, 10, 1.112095868943983, 2.5146077362907584, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 0.8279794192337439, 2.2336621931378002, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 1.2413548212692271, 2.7677702806675724, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.1646307125933144, 2.5216160632501197, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 0.8232009586764216, 2.2223533446503527, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 1.0378411419162632, 2.3233318515951598, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 1.258942181365722, 2.560634312996441, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.2097694247951054, 2.517691948672898, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 1.2121208437373143, 2.774552467568277, 0, 4728, 8, 6, 20, 0]
  - [48, 10, 1.3879916251939182, 2.8736675903873525, 0, 4800, 6, 6, 20, 0]
  - [49, 10, 1.2090362229813123, 2.5234701601699894, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 0.7795527660435669, 2.0967910965812617, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 1.067599504794519, 2.6409786571591383, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 1.187570852806817, 2.5625180022094614, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 1.519018441140848, 2.7400930870222413, 0, 5300, 8, 6, 20.01, 0.01]
  - [54, 10, 1.792097606725928, 3.2568233403300124, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.218616609958672, 2.7114265456805646, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.3472665585686556, 2.6889560973737856, 0, 5600, 8, 6, 20.01, 0.01]
  - [57, 10, 1.3944932525116056, 2.9583615621561976, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 1.7779495269568835, 3.137413055678126, 0, 5800, 5, 6, 20.01, 0.01]
  - [59, 10, 1.5073831732942404, 2.903641762297014, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 0.9936435594180238, 2.164437866517928, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.239081555453794, 2.4294999272038824, 0, 6100, 5, 6, 20, 0]
  - [62, 10, 1.2497198096036812, 2.4415430312270345, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.311627746844525, 2.627066410221277, 0, 6300, 7, 6, 20.01, 0.01]
  - [64, 10, 1.3806685580815454, 2.5775881103943457, 0, 6400, 5, 6, 20, 0]
  - [65, 10, 1.5262173195135353, 2.7396687510236357, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.8891287762085807, 3.1595225766873467, 0, 6600, 6, 6, 20, 0]
  - [67, 10, 2.0060637896407623, 3.2877399639264695, 0, 6700, 7, 6, 20, 0]
  - [68, 10, 1.3438834282803576, 2.525729264519384, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.8008069200243038, 2.955943940482308, 0, 6957, 7, 6, 20, 0]
  - [70, 10, 0.9467541110982584, 2.228655712447626, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.236480370622837, 2.350610704940026, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.494139408494679, 2.5376153252236326, 0, 7200, 9, 6, 20, 0]
  - [73, 10, 1.1871025705996465, 2.502533542438537, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.1809000469741804, 2.4917224987763023, 0, 7400, 10, 6, 20, 0]
  - [75, 10, 1.3759249578201744, 2.7024450964507585, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 1.6057351366207098, 2.8555773909773543, 0, 7625, 9, 6, 20, 0]
  - [77, 10, 1.3559680286679494, 2.519542297528462, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.3306671713625555, 2.6967273490640338, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.5740398701190998, 3.006678559216131, 0, 7900, 8, 6, 20.02, 0.02]
  - [80, 10, 1.6102837968473518, 2.7141905491507567, 0, 8000, 9, 6, 20.18, 0.18]
  - [81, 10, 1.5698313466419156, 2.806438981931085, 0, 8100, 9, 6, 20.25, 0.2]
  - [82, 10, 1.6957895094538784, 2.974693491744588, 0, 8200, 9, 6, 20.13, 0.1]
  - [83, 10, 1.8214619386249153, 3.0228781032490395, 0, 8300, 9, 6, 20.12, 0.1]
  - [84, 10, 1.7842733278210847, 3.147413045161321, 0, 8400, 8, 6, 20.26, 0.16]
  - [85, 10, 2.128574261957545, 3.1917110609154298, 0, 8500, 6, 6, 20.21, 0.15]
  - [86, 10, 1.527057600565972, 2.8986867325164374, 0, 8600, 7, 6, 20.27, 0.23]
  - [87, 10, 1.860698707962956, 3.1881912045058654, 0, 8700, 8, 6, 20.11, 0.09]
  - [88, 10, 1.538195186689543, 3.0166464337813226, 0, 8800, 8, 6, 20.2, 0.19]
  - [89, 10, 1.4575649452164074, 2.8478391718842966, 0, 8900, 9, 6, 20.11, 0.08]
  - [90, 10, 1.633860154585503, 3.0817035622459117, 0, 9000, 7, 6, 20.23, 0.22]
  - [91, 10, 2.0564552917655994, 3.4271939940552265, 0, 9100, 12, 6, 20.17, 0.15]
  - [92, 10, 0.7788673401837114, 2.312967368887129, 0, 9200, 8, 6, 20.09, 0.07]
  - [93, 10, 0.8920402597370146, 2.3038631148851914, 0, 9300, 8, 6, 20.26, 0.22]
  - [94, 10, 1.2121708400819253, 2.618011924625697, 0, 9400, 7, 6, 20.17, 0.14]
  - [95, 10, 1.682506292780287, 3.0168887638143027, 0, 9500, 8, 6, 20.15, 0.14]
  - [96, 10, 1.758789313461168, 3.2036257020673604, 0, 9600, 10, 6, 20.21, 0.17]
  - [97, 10, 1.2358285202580603, 2.6710265246942924, 0, 9700, 7, 6, 20.22, 0.14]
  - [98, 10, 1.2228552882452093, 2.9513501486912057, 0, 9800, 7, 6, 20.42, 0.26]
# checksum fnv1a64 e65e2a3d6bd2951a
