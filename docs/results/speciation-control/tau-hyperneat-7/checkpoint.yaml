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
  target_species: 5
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

rng: 8468586639523590179 4358461985012694444 16651906815126331758 144628708156245209 11138247577780252944 16816966111038047453 4703338118785275053 695985672909480377 10380283420071146760 3893471724044868648 1969332054578637421 6598959501289093972 3762028990769982902 12376092969229772166 4029115164575771266 11068889504319785365 1928433798447325505 9789360272978555543 880229385324421282 2415009854514314378 13855102389748525753 10797958758112749547 15464979991970127287 7915700704925189364 9116745303997068549 15017315720272311032 828031680863596029 1637036096084603667 6507187427115735368 5298639112865822464 8133958175120543875 16276608054416855054 4457072811505551218 7169349460960907099 3723154174102781584 15773064347578344512 4764588979578157802 13972023499073252626 949635854429441392 84788060874051003 17455538133762256964 14863688837618850231 7867067011769022874 3225515735669743976 1263419546651066879 14883664625645449945 10712431505490850087 6415355792369057715 613394069675474230 16990779807958887402 13247519781532048474 15369151855750438942 7220813643401107310 10935013749443395630 3977625841059986664 11371506786826985232 12824150987195983139 9343512385641558657 10583172330106989803 2124196982853190924 12538125573161312499 16541581206228691048 16621401663762447135 7493792422771767108 432178834958801352 12404493336499777451 14032721628849450204 2860941517545366818 6023557286013301632 1290417443090836940 6357263280242541896 11653368905108931855 3866297095063433644 12804247407154132504 12429760314855660973 4827910924384268214 11098564573130617317 5872583893814246535 5086353530095156322 11054917678251826937 15175266178118899523 4923541987835924679 13337512326384605703 8059576638443189270 17444229617053136102 971208718312856719 17288805505759299870 4040393996341624599 2719936755487763234 9297471980516450293 5490802705258137236 17833013622840963570 188894497181246675 4310920042041026048 18170251323778311248 10904047889572478102 3312970763676416953 7325381948343811167 12051943879993577468 17810764045006192802 5868830701042287946 12108407732488821937 10504764768851199506 5392720171008684334 2175474280859720269 16959388640448265740 11403222976075713315 14180484760477346811 1335920322452741904 9729168489713003102 6582475460125335637 11340599109311779726 13963692017018187703 6855374468124920601 2138193421898835546 7717505294772399869 6715249264278425705 5414453158214224051 13741745999407453890 15880660747882211371 14667227242859679196 4538967205624264591 6132881057009156015 7223899788620555101 9386843484106520435 4269326885545809814 16854308214105112263 1662166260234548492 17531412336675175691 3978654957835544964 7692067659532850024 877198681059116207 7358539632463989858 16564258670118285116 13519183106500703428 9943162713059025243 8016068968152368353 5765273011303629104 13461206895765677398 11262740288940359370 2757850678689812150 7685597959087941768 12391277281863583344 8913015951549571160 14599544972966605533 7351117742185825667 18020869994672830672 15742470899064008391 18192842746929778618 5387449420070888110 13297884883923883786 11580438252861747451 15543563028299593278 7562771258065364208 9714882009892975719 2562625922182977960 6792409058825351568 16085534582729272951 16243412860853649222 16908577205026890481 17028696496939235911 11997663912228054144 2600038546592027144 4523286491225221469 13310333823675824022 5589876908386270780 3909172133312171140 5059567612628376797 10792069607925575442 16100929505470642998 4339153928988203792 9920171140313073065 5019160615571334357 7637128536222211137 6698220196026796005 2344051480323351737 16257644913651818181 896466948289521164 17917589509718272564 855452218729406444 9532573391052479348 7801284322320693163 12540515592457089415 6120905266191760729 7524048119791265705 13001083381477990889 14687492997501659412 7006125014738123410 2389620190722488086 14163748140891015287 13855272624776403078 9681292897405850684 18253093974305844177 622077947447283858 9573373799799517376 5453839243402075112 4227660623831327265 2167426002739831566 9993971651591733026 7085753126570402746 18127252105736248048 9888011237245203436 4593319193492529889 16800956913169215343 9918995547950366818 17984293403469279545 9242259433918868191 4639144082123279090 8946118333616140047 1756427858900244208 6436043439586528925 10003363398629330197 238351323839867513 10454855248006158794 16707731458007979308 16913522172610749543 10520527472196494325 468156865494201308 12793167195269926454 1577326635580432162 5394935080059068301 13976073186450464131 9747390599521362158 1325555048395575845 4136413255014403136 6893002869514571913 17392695615234125691 16838547700272464393 12204586680711060846 14344095023353856172 7983289707355350116 9424828671072533412 11798340516997002612 3578630018922540830 2160509280525212163 14294828956006093968 4109889749075354145 3893957628267953099 15480887694131928715 685600504758935054 6542594350890973004 6958839749758532862 11015068595908970423 4407824867770640941 1252076636804092035 18231331022626479086 7817777499985151295 3213426279448316433 16183782639889217827 8572704660636012807 15638292849942099800 14316336426328813289 15146959384768951321 1058573507728977382 2273275594501087231 11605136878952174938 1160286079114044744 2566607740268405621 16484700389405337963 7501671103294768649 8445744034301644329 10764658004635202906 17757380333352275625 18239877864000248346 1221607898045201416 2610049019582590162 11412701981626195143 12208191931595971958 18383474308306806295 15310624688392518078 7663226351797041639 3304562535793617138 9256218737315617555 12427184112234440246 17427703258734181296 2929039479486844012 710917949008075549 15195759045754064934 18443450633164562520 14346351306710077148 11731211373536709183 491383866678457072 14570265124285925564 8292487753444243901 934197816174803117 17516045665259334007 12166324358947434725 14636391542646570421 7647346404952373691 685978704766131865 7460339352040334792 1745670552318994612 13871669941945499599 389955421865380456 17395568145810131130 6901420595306748386 18285470508831936938 12087823001727851039 7791595863276696857 1051459337044815318 8641195826711221124 2232909443114170797 7908843088622031889 6987984112020575325 11897177640754727028 12595221186831376393 9116218517283884381 7050631865276571061 3918667383752263938 16132860105473168646 16298691728969562399 13389147759223543888 115
next_genome_id: 10100
next_species_id: 118
threshold: 7.5
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 7, 21], [10, 7, 23], [11, 6, 25], [12, 8, 27], [13, 6, 29]]
  splits: [[1, 7, 10], [3, 6, 13], [3, 8, 12], [4, 6, 11], [4, 7, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5085215802869547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5913009342358206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4538337188080398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0414993780498971, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04349014350794511, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7305263540918718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11214888303407045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19491147407253773, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.203958396459836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8693685930077844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20733218936363745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5490926515930682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22171015019891444, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7556589708746662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1176757511247524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5544445963046748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35045273277697087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049238721056614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3571940003226175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16039887393483787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1420923735025128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1629909811249126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7793826427936241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1598419856554703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.043954917706602, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9987910222295445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9123044012668723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.683121252189284, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10218155334382106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8663628265319445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9113912731887324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9767782723203292, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8309666772184507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6883134320470774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23692138498423376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16740870640827143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8931021497235532, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8976757945424512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045796555224075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9113912731887324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.062858704922486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4616057815313799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21493533411183097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.147570379104784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23692138498423376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8568983882861401, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7965206815869124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4898266844140224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460010345027856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1686551888142562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3976604155820933, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3950280732484788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9547479413040763, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5781601781535883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3849755856276974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.148294533369541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12858163818057733, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5514290547029863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5233394621202243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6126299314159565, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4478753817649836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049238721056614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3571940003226175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.2323352568532826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6662213707320268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.626373817803326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4359392800330039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03896628339512968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.834651650460454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2779402126344434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12287004718641181, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20585900768340404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8921900039165378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39160152639667833, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.825026481359121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1689088100875895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.436787334476173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1322865553336379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5145859493728164, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49133642797785354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47384512386612754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486268821159172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19233062574694135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.868992068764195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02104045125051697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.009993709466403988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.272989888883903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6821908775083991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.931553500431706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0701008027830878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19840199042799933, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08582029960829396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6331538865064039, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2379285538431467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5112762701909295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5003369614366777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4420559586303334, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16669853320164482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2507689785942507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6206059040866783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3175470964443028, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3078668848685361, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5644307472145786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378751185126051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3116299905120765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27078911443152714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6995471977025574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.277310330020496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08175483060583373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.795334627410085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0476267687008898, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01564875313369138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9239078894114447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.190411706177059, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8747823700527891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19233062574694135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11412638831829686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26459766282537056, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2338476502003333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4429568595334167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4730800341047858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6381887307588998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9792662708609587, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6662213707320268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.626373817803326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7178609440935577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9835349222130432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03896628339512968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2566004442525824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1226667003979976, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6892178328944822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.186245825669706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0084561185733794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.651068825358596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5412135024745464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2500613774624587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2769067063829636, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5178451569320539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4359392800330039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.711340581846645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16606605815319495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6892178328944822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09264289073416188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34291683524474625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.380852881455214, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.436787334476173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9646474610748317, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9370265802544642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1598419856554703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13129781967483917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6236730995987734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0873579754367455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6662213707320268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8134678237873176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5085215802869547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.711340581846645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3344318617865762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03896628339512968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13853449219624098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.31252300583632975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11214888303407045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.825026481359121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19491147407253773, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5814508161960865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3994027369199249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25171772490718125, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6039665629015776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26613290153807706, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.483906812614482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8550569022603582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1622274473631578, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22748941302738945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6688420433667355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34591776517240747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38781253272024285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2958764697907441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.611872910160251, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4919105200195473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.653356683807976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787833855752818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.008905376457473746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04856104202502787, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.606652475171813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7420292185400337, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2926921652843557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0878255511768482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07026996321802464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.966854307761647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.218250992183022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2950952661121302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5003369614366777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7372508987232589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0311366890010632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7876307974145953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7794016134379649, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.022330646875349, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5537739507561223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7719263559394385, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3175470964443028, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7827789443066019, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6692144477367841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1099305659364602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32802483140665695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6039665629015776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21493533411183097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24243557186030976, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.6178626107957186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5645203756612298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07026996321802464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0374025776536475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2379285538431467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0258390792864716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5003369614366777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7372508987232589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0311366890010632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4675418241559246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.018250872785603472, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2033064388634344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.46101230066793447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6807116797953507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5537739507561223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3175470964443028, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.145082330295888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15675921666621284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29295538386360387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5645203756612298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2543209736558847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6543883267235537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.111409618883387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7366654436858189, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2392382453684518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.19210208719570088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3970982966315177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5810454675739691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02536767666403361, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.030305724711052473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5694787707175084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5510869366172348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6594751616785657, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.678702132883653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19491147407253773, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9025209594753595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0234368070728264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.07728129968868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2917250154154774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1649108996879827, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.3294424942142875, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.055014529566200565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1284098424518867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2840701607584176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2627207482734838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8594177733961273, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21681211286521185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24618263454141126, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.040570000272284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.015107746886195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14151710606298679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0264192340292801, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9828294243013351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7025695629133013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21124337267105942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0242978634746305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40511749190423574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31624075465807044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.675280392891467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3758988910541548, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.28362799139399963, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8385527068332845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.325876369414517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7462941913724269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6931826452855493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6290915310495991, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9009653345192503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5083458599476796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3798431084809168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7612814490989122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6135294747035928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.366386395172092, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7048836340790556, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16938592309610023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045796555224075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5645203756612298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40451438141634755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9605371045617441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5566965187840058, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34651890673830515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6326772949657236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2392382453684518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23692138498423376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10513654063413558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24885447503360628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0029868696175638365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8704867639959522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5085215802869547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5694787707175084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1426857454994366, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2807291843540558, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9571699622936107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1135863383363385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2717808866415843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19491147407253773, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1654096813680977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4186131842565766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3037778015398167, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.065745696726688, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12779920070352058, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9276922644234769, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22303270280944887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6050504744197263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6039665629015776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21493533411183097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2507689785942507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4255922442921436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.528674737861976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2494133249281031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5522829029498477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02631238738467618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5406926072940628, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49049718822529104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2131136005852539, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.23911943845847, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.152616255512123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1598419856554703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02104045125051697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6821908775083991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0887142182379377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0550950633498817, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2205474097936055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5522829029498477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5923961540348038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1208366143115711, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36467020807896333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6340141629899807, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3159144650092731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16312037561005932, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41050412176887285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6858281606895233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378751185126051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4919105200195473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27078911443152714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787833855752818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11682583999322611, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.795334627410085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2754558451396036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6309303483660553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20009993620496885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09624306293469778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.88789646180631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5502150003109191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7685989787418759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5676985548579903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9500755520308928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16117451289582266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16580909170941796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08910522212400346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6588687261146715, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2512949173138224, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3175470964443028, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10694883539462227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3620434821841922, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36234656958617195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20784277513019986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16117451289582266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49656905283399116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16580909170941796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08910522212400346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4373119808701555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06706064209795587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4940843766135343, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.038795687991563854, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5241118644830185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9650452785492334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8511523081222652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.113770817001878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7014556156836482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.27202212515914, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5108196476175773, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0549547225650011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.230978208739383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45648284278476425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.050627135902971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3267192605842265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1780748999430672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3798431084809168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6741052784146192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6920722280615809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6627985916613, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.095555400368321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6240675751914013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2414300784513688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43527149362964324, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.39160703965724597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1768596753081524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.254342177848006, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4996023166013642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7505185742109475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0900923142832468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3182844704021752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7933363249377834, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6437287653024977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06548160836645822, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3661343115549327, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8385527068332845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3843982218092081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5522829029498477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5923961540348038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3581590110856605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6920722280615809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5474629573129772, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.548840834207982, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2611927190877594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.325876369414517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45648284278476425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.725609423612228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1780748999430672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3798431084809168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5733836108598144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6920722280615809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1501858175294535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08597994522324215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1459667662069684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5544626411890227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34617140218567943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2715002335679635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.842862996167308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0696722594438217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3012456494890932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7487401966727105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4835297101612439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.293846145141638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.366324925331985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1799644697540568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.33258281858135597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19491147407253773, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.611965481872935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7627090751003931, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7578430903529787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5645203756612298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03896628339512968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0258390792864716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27078911443152714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12287004718641181, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0189196270264982, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6892178328944822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.72264151993036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4630749310920366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7712895036444543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1689088100875895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.436787334476173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06020410130116349, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8385527068332845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.325876369414517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24264042916915374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45648284278476425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.725609423612228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1780748999430672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5010955762304916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33582300262660314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10268146369637132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4300790186097043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8947425664504653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8606199540330081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486268821159172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19233062574694135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5311875078602464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3466240428071394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8996725386161023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.272989888883903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6381887307588998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6299543342448843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.931553500431706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.711340581846645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.453993578828094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03896628339512968, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6726753590538477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3904067475563848, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5319815381118521, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20121008913758054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1768596753081524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1322865553336379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8587436156985169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7070462511566201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15184693213569245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3915792128021224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9486268821159172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3808324553362652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7358416325080208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14655897392058606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7331495225870415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5397652332756921, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3537046883400143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3530373713946021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8410711212615827, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6050504744197263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4919105200195473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27078911443152714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3536040069901272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8701126703659714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2507689785942507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8950616504390589, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3433548358376909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1322865553336379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7937678619542496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8996569018786706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.45334617851257664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9576840420571381, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3971966278789567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11692264311338774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.143956173255235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9787983852536695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48034617818587083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2918163534892857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5537068517364485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8947425664504653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0139389547416586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2535991840773488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6600674032501788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3466240428071394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7358416325080208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1464115852722765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6381887307588998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5412135024745464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9632473783374922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38782061659790923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9000241397758997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8328208778526863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07026996321802464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2379285538431467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7285426741970568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.666435056868915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7876307974145953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8390114744023422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04656647594080701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6206059040866783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1768596753081524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7240487071820265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0192132954505895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5085215802869547, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3231509330503313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13853449219624098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.859377979068884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11214888303407045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.770719136312007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.31780292034538327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6334910252060605, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8587436156985169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7095649299325959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8435167973206084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10371838971471045, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5421551018416433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03371468743751849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3842767492045387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9796356247722907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7280812897909978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8587436156985169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.922123077792766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6101216962673124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7233468792976774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9485252483043944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9796356247722907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.793256614680439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0899199037730845, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27648975247177887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5164749545986691, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5750325376781742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5195942042950406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6195946625670588, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15636894201657625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08910522212400346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.318413422073081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0550950633498817, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07867953446162246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4535416115227176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783701373770895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3949013581636092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39258589988807635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5923961540348038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3701779014864398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09624306293469778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.701054360797921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0718502178650813, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8456712914617209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7804274614996503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0534827943897982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9267430043761877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8964593717873247, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4722439283054255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0311673999497617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23692138498423376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0533135765192743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2413932533796976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1528558698541121, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46247741333821824, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7937678619542496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14028092494284952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.317498970469412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.305230668995424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9267430043761877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6647348595880032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9356710343870087, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5201871491956465, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5736115345854158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.517519305576157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6642152679796194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21581649450994012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1458705075312405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4862537313469246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07003831145537359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6821908775083991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1768596753081524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.187037982047124, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.027573395189364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3272931123299365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8435167973206084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04905442339824803, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0258390792864716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2533925460285082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5199084266591182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2392382453684518, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6173521220855014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.01776480523649912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43716495211310213, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8456712914617209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7045796555224075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4044754466874978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5647450759853838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8435167973206084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378751185126051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4409385889320857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19468662980870544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.82395832414448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3739771034999908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7965206815869124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36583462361330965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2281122173072676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6441223558576554, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16026907593377404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07026996321802464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6324322822631059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2379285538431467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.463817703565949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7372508987232589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8151677955480123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.091890450327347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6206059040866783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.36612157567308423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16026907593377404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38781253272024285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7173497514854743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378751185126051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4919105200195473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.661414332603452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8632955171078984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.632691427720608, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11214888303407045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.719915454978456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4484156309704685, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7609017301247601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.881104958014588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3208676257246683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11744435775317597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04820632314917772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5206114390677161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5362353240571023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1768596753081524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6878025051266774, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8106862042640062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16026907593377404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1867232669323715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7332236212879695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18923774407386507, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1598419856554703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9010638781915661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5909884635461717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16504555571647908, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.795334627410085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1322865553336379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8385527068332845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.325876369414517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4355807720229321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16026907593377404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45648284278476425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8003452431774258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.741835269545322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3798431084809168, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9948749260667165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6920722280615809, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3647664306652285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6121092191006587, enabled: true}
  - id: 10072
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
      - {innovation: 0, source: 0, target: 5, weight: -1.8947425664504653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.552182673938997, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0385802253781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.38371845895525036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9187082339139683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19233062574694135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3466240428071394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.272989888883903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5400196854508816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24618263454141126, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3699933674723236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5522829029498477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14151710606298679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5923961540348038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8834725072996752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12417973951718175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09624306293469778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5045408736081585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0735164388645169, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.936346745604723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6050504744197263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6039665629015776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5287836141650215, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20855956111928775, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4884888382398864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5980367860088079, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7805983930600224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10075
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3296431325221436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8485239738261637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9767820786720938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0191789704324687, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.732900919017268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2507689785942507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9796356247722907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10076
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8947425664504653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2247461635012664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24263604084331875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6050504744197263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3466240428071394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7581934551748548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4290710323145246, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.272989888883903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6381887307588998, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.1452428612747165, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7188548044865782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.747867643141322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6079617115801632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4047038599316188, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8500648091327851, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1780748999430672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6317298397562192, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7092772296805725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6767905171641524, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03329175797748818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0873579754367455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2079950905091927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.325876369414517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7049741290581626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.441603752360228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45648284278476425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.725609423612228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1780748999430672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5141742674801282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5575291192750026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22406875243891428, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.390089796785776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20727738739555562, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0011564729002775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0335285907327916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0358748606434234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5074787212773441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1799644697540568, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08566165601345582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6396274698334061, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.468184261142988, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6817281931821824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.062819540892649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5743961741200532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2899592408714773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3466240428071394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7358416325080208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711413704080557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4534188591421944, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.318243992277774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49891601671050434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8319043564207267, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1284098424518867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5694787707175084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0638877807772148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4294402281425873, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.081938763253278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24618263454141126, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5538314391543132, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.628428332677312, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16026907593377404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38781253272024285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1378751185126051, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4001925992718576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08703587317209499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.800772176345451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1740922143327244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8727089274362902, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1322865553336379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05467853765318553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1076466492839605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0456974728259585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.19233062574694135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.396548322464551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5003369614366777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3656588655852244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7876307974145953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21742384224200234, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6206059040866783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2029319227704036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5829030019700229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8489570537471814, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.086195786882389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9900753633147488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1598419856554703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1589396299400565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02104045125051697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24618263454141126, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7937678619542496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2313710905783208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5694787707175084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9267430043761877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8923884268175175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6446400564495909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13853449219624098, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11214888303407045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04826230963321504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.360871274641735, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0873579754367455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.5412135024745464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2230779849094118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5058327966557461, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6929192651191258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2637797706530165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08214873820528121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2995882908290868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0285707021042771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4425851420205877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1284098424518867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.138961503636622, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.23497916583094186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3731277466117186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.9405279609770547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22893948819865306, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7031232071110871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2280170023488053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4186131842565766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1284098424518867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.774998725253217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09624306293469778, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5361314155665944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1394876788460957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06564848892151165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.523707203780193, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.516941184045125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1395773277533796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7383460176398207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9360426594821218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3827315546599883, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2533925460285082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7492214134126953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3947339215598674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.237294524556926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24618263454141126, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5214103077986203, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8373561466886916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.986729990284048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6050504744197263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0460105029992246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8870671906910552, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9796356247722907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8598227130438874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.008592578114523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.09347050172435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1628353076002194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.021375708657068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.365950381595072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16117451289582266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40479598617447404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3571940003226175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10786646085108145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4954663374891015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10526953602200062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.015703781028227504, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5488814972870126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4006500855339323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06846629808207727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14151710606298679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2666401941119607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4038974327961495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12417973951718175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.561938443978819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5144746618479457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5569081315377167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5116607155040778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2172285936264533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.025667995897623364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1284098424518867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026095372862082217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.037961466983796974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.037950658451790076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9086761592486636, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4650666494263369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -3.2455276963018926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7987744058135898, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19138473833645797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4359392800330039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06466995004308579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151774687030084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11606679007408599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27078911443152714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44198686018207645, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6892178328944822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.627445125812256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1069473760450532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6752562894832326, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0629896867739885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7911206982776581, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6439678095628265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6635897046826101, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2246164462765057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5716757224629663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.281407331722603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3763077934114307, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11606679007408599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02104045125051697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.533173660012539, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.09634016220845748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45479457895604547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6821908775083991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8529065613653328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.793256614680439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7911206982776581, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4354843155738033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5050258425578914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07026996321802464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6459019671421184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8834082779838657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8508620190683267, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7372508987232589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0311366890010632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6821908775083991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.561577586291809, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3345068472757604, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.793256614680439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3839816148285653, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4810486883928276, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8013772959373462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20172857327003124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0178823012162868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7095649299325959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8435167973206084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24641843241179273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.372872315520056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2583526926869955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1818430338898303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.28659610625595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36583462361330965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46247741333821824, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.626373817803326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9051335559254255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1898701236050484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.414768002174039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11606679007408599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015528642927062963, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.103639453574668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3859461397219638, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26164012002649834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3051381858315259, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.825026481359121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1689088100875895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4369848904847082, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0550950633498817, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012907426620824475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8693685930077844, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12906348700478967, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.820084172625432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5833498335608938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8410159533893244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7413491983700395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3373312869103884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7529212083086745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8207709544581957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3571940003226175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9283249321364725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.1658824689014438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3915933790059607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.793256614680439, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18008969680922904, enabled: true}
species:
  - id: 22
    best_fitness: 10
    last_improved: 24
    created: 13
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2064209750516246, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7702784889786605, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4687222637000765, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0309589641252654, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.949846149900249, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5009431751816145, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9345131648240019, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.26686431863907106, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.13310309880680982, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3967820612831767, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0058424626720461, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8637418514897361, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.15457818405622226, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.1144095669622855, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.402767050840459, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.3384854678418456, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8998905548391887, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3175470964443028, enabled: true}
  - id: 117
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10043]
    representative:
      id: 10043
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4495782139801805, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.533318852861035, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4996023166013642, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8301519456545606, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4314558518464737, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7505185742109475, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6288710427217548, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0900923142832468, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.3182844704021752, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6451216677861625, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7933363249377834, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3404836922387887, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9699971861025957, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6437287653024977, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.22733581791676355, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8739841475068397, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.06548160836645822, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9734766467394351, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8209450883271088, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3661343115549327, enabled: true}
champion:
  fitness: 10
  generation: 7
  genome:
    id: 727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08424472066138389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5222107039429965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.005491550830568098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4991954347257956, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.004473074424515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9666562771935867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5423912239037145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5893709755433956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25679808865928694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.898934648382737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41849975643598003, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074901266289424, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.058590823674679327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0926369197598582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4825277715802072, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03112014049490197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8442898447984393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3076922669550959, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7330850218702023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13256812247077698, enabled: true}
history:
  - [0, 0.5205183889036245, 0.006718528129294525, 0.05271585689799535, 0, 28, 4, 5.7, 20, 0]
  - [1, 0.5205183889036245, 0.0077308917277202635, 0.053822089430737186, 0, 100, 7, 6, 20, 0]
  - [2, 4.380327083274329, 0.04900845528127053, 0.438383643407778, 0, 293, 6, 6.3, 20, 0]
  - [3, 4.380327083274329, 0.06405098448429528, 0.46114607568875676, 0, 300, 5, 6.3, 20, 0]
  - [4, 6.751606492250157, 0.21812828800193493, 0.9237800714723728, 0, 401, 7, 6.6, 20, 0]
  - [5, 6.751606492250157, 0.8845667331002203, 1.7576865113875622, 0, 500, 4, 6.3, 20, 0]
  - [6, 9.869595228726716, 1.235330326921212, 1.9948697412834926, 0, 679, 3, 6, 20, 0]
  - [7, 10, 1.4426206334123757, 2.381280149686659, 0, 727, 1, 5.7, 20, 0]
  - [8, 10, 1.1798499151469828, 2.372399136946801, 0, 800, 1, 5.4, 20, 0]
  - [9, 10, 1.070368416268888, 1.958309066238309, 0, 900, 7, 5.7, 20, 0]
  - [10, 10, 1.4893831404355007, 2.2549956494997656, 0, 1000, 8, 6, 20, 0]
  - [11, 10, 1.7533665258899875, 2.73520517815003, 0, 1100, 6, 6.3, 20, 0]
  - [12, 10, 1.4311679750823323, 2.313908111351231, 0, 1200, 5, 6.3, 20, 0]
  - [13, 10, 1.7083877320462186, 2.4238748429999313, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 1.295797578018306, 2.1663639479785477, 0, 1400, 8, 6.3, 20, 0]
  - [15, 10, 1.5379236770047027, 2.4281538116695347, 0, 1500, 7, 6.6, 20, 0]
  - [16, 10, 1.6653521543709444, 2.5235228066412803, 0, 1600, 6, 6.8999999999999995, 20, 0]
  - [17, 10, 1.9065700954352252, 2.6907789395202917, 0, 1700, 6, 7.199999999999999, 20, 0]
  - [18, 10, 1.915272226980407, 2.4755371910814765, 0, 1800, 6, 7.499999999999999, 20, 0]
  - [19, 10, 2.17301293898968, 3.069446229983769, 0, 1900, 5, 7.499999999999999, 20, 0]
  - [20, 10, 1.6420098455172687, 2.5795853590293496, 0, 2000, 5, 7.499999999999999, 20, 0]
  - [21, 10, 1.8221669596409604, 2.7666971486550516, 0, 2100, 5, 7.499999999999999, 20, 0]
  - [22, 10, 1.2796453340570084, 2.0680131647902122, 0, 2200, 6, 7.799999999999999, 20, 0]
  - [23, 10, 1.945033787808232, 2.970100554383158, 0, 2373, 4, 7.499999999999999, 20, 0]
  - [24, 10, 1.632355632980595, 2.3863652838307288, 0, 2400, 4, 7.199999999999999, 20, 0]
  - [25, 10, 1.5652229975620509, 2.501109679379503, 0, 2500, 3, 6.8999999999999995, 20, 0]
  - [26, 10, 1.8775776487470697, 2.468737919088492, 0, 2600, 4, 6.6, 20, 0]
  - [27, 10, 1.4175054928986754, 2.1536342950889242, 0, 2700, 2, 6.3, 20, 0]
  - [28, 10, 1.4367278088909603, 2.4642244149282866, 0, 2800, 3, 6, 20.01, 0.01]
  - [29, 10, 1.486294877031211, 2.4683135642214142, 0, 2900, 4, 5.7, 20.01, 0.01]
  - [30, 10, 1.6890304579833275, 2.378304712498005, 0, 3000, 11, 6, 20, 0]
  - [31, 10, 1.9441730765549976, 2.3222282906976024, 0, 3100, 9, 6.3, 20, 0]
  - [32, 10, 1.723776464298718, 2.548269121309761, 0, 3200, 8, 6.6, 20, 0]
  - [33, 10, 1.4735013963453474, 2.2472918048831865, 0, 3300, 10, 6.8999999999999995, 20, 0]
  - [34, 10, 1.7449985460447308, 2.3604028976636995, 0, 3400, 8, 7.199999999999999, 20, 0]
  - [35, 10, 1.6048519113703614, 2.491732748399049, 0, 3500, 8, 7.499999999999999, 20, 0]
  - [36, 10, 1.8489455940370303, 2.557837910151635, 0, 3600, 8, 7.799999999999999, 20, 0]
  - [37, 10, 1.395953718338227, 2.394437929914902, 0, 3700, 6, 8.1, 20, 0]
  - [38, 10, 1.7976317740010517, 2.706245226072296, 0, 3800, 7, 8.4, 20.01, 0.01]
  - [39, 10, 1.7222887279682377, 2.663711081998697, 0, 3900, 5, 8.4, 20, 0]
  - [40, 10, 1.79221195982943, 2.4979988918353944, 0, 4000, 4, 8.1, 20, 0]
  - [41, 10, 1.6551444559134174, 2.498456139515711, 0, 4100, 6, 8.4, 20, 0]
  - [42, 10, 1.3228854344877012, 2.1055646489001933, 0, 4200, 4, 8.1, 20, 0]
  - [43, 10, 1.3700443052049511, 2.35603527015501, 0, 4300, 6, 8.4, 20.01, 0.01]
  - [44, 10, 1.6985103265093895, 2.4398559410786542, 0, 4400, 4, 8.1, 20, 0]
  - [45, 10, 1.847397092085078, 2.3053846504714754, 0, 4506, 5, 8.1, 20, 0]
  - [46, 10, 2.002929028433309, 2.5902931409555445, 0, 4600, 4, 7.8, 20, 0]
  - [47, 10, 2.072907215818357, 2.795631044427958, 0, 4700, 5, 7.8, 20, 0]
  - [48, 10, 1.9521485782595491, 2.5795100932973836, 0, 4800, 5, 7.8, 20, 0]
  - [49, 10, 1.6771494165213499, 2.6275331780306903, 0, 4900, 3, 7.5, 20, 0]
  - [50, 10, 1.8509441850590118, 2.6743633192197254, 0, 5000, 4, 7.2, 20, 0]
  - [51, 10, 1.964360736955537, 2.7957634724192753, 0, 5100, 5, 7.2, 20, 0]
  - [52, 10, 1.5023438020601165, 2.442586663389675, 0, 5200, 5, 7.2, 20, 0]
  - [53, 10, 2.1259659870376417, 2.9967126073117885, 0, 5300, 8, 7.5, 20, 0]
  - [54, 10, 1.966762014422222, 2.6374734040795436, 0, 5400, 6, 7.8, 20, 0]
  - [55, 10, 1.7597031020885268, 2.3718556670992794, 0, 5500, 5, 7.8, 20, 0]
  - [56, 10, 1.8257295210276725, 2.7073193780800207, 0, 5600, 5, 7.8, 20, 0]
  - [57, 10, 2.05674328864825, 2.9869400432036084, 0, 5700, 5, 7.8, 20, 0]
  - [58, 10, 1.5720998499569587, 2.5573982316140924, 0, 5800, 5, 7.8, 20, 0]
  - [59, 10, 1.667648283823744, 2.570343662566821, 0, 5900, 2, 7.5, 20, 0]
  - [60, 10, 1.6916906020529103, 2.644966336692954, 0, 6000, 2, 7.2, 20, 0]
  - [61, 10, 1.521688217061415, 2.3585839781934363, 0, 6100, 1, 6.9, 20, 0]
  - [62, 10, 1.15156152271024, 2.2633931063800765, 0, 6200, 4, 6.6000000000000005, 20, 0]
  - [63, 10, 1.2410063947607364, 1.885510317718209, 0, 6300, 8, 6.9, 20.01, 0.01]
  - [64, 10, 1.3913007699713846, 2.2881189787071365, 0, 6400, 6, 7.2, 20, 0]
  - [65, 10, 1.6989027178493958, 2.393914034759353, 0, 6500, 4, 6.9, 20, 0]
  - [66, 10, 2.0395564361455047, 2.8825120117358622, 0, 6600, 3, 6.6000000000000005, 20, 0]
  - [67, 10, 1.4559370976515178, 2.3908787586623124, 0, 6700, 3, 6.300000000000001, 20, 0]
  - [68, 10, 2.0917404058458406, 2.956664228943108, 0, 6800, 3, 6.000000000000001, 20.01, 0.01]
  - [69, 10, 1.1852778469358913, 2.267064132137667, 0, 6900, 4, 5.700000000000001, 20, 0]
  - [70, 10, 1.579958594429168, 2.3120285285996505, 0, 7000, 6, 6.000000000000001, 20, 0]
  - [71, 10, 0.8225096924455948, 1.6439617695982054, 0, 7100, 9, 6.300000000000001, 20, 0]
  - [72, 10, 1.1718498033901177, 2.099690795950557, 0, 7200, 5, 6.300000000000001, 20, 0]
  - [73, 10, 1.5805318990078223, 2.5024562373442953, 0, 7300, 10, 6.6000000000000005, 20, 0]
  - [74, 10, 1.660045029033778, 2.65959587080669, 0, 7400, 8, 6.9, 20, 0]
  - [75, 10, 1.7365720916595362, 2.6495989371045883, 0, 7500, 6, 7.2, 20, 0]
  - [76, 10, 1.9533536001126226, 2.5404460555406185, 0, 7600, 5, 7.2, 20, 0]
  - [77, 10, 1.886429509343317, 2.6938382691844382, 0, 7700, 4, 6.9, 20, 0]
  - [78, 10, 1.4562867967382789, 2.4661282843492405, 0, 7800, 5, 6.9, 20, 0]
  - [79, 10, 1.7487760133227175, 2.4801255775444093, 0, 7900, 7, 7.2, 20, 0]
  - [80, 10, 1.70522033214321, 2.4490628280750486, 0, 8026, 6, 7.5, 20, 0]
  - [81, 10, 1.504241830655074, 2.3020711341162126, 0, 8100, 7, 7.8, 20, 0]
  - [82, 10, 1.8710075869243277, 2.468729219722452, 0, 8200, 6, 8.1, 20, 0]
  - [83, 10, 1.72352174725096, 2.6160127052475213, 0, 8300, 6, 8.4, 20, 0]
  - [84, 10, 1.8636484992726603, 2.600338303531496, 0, 8400, 5, 8.4, 20, 0]
  - [85, 10, 2.004632278642254, 2.638083419337895, 0, 8500, 4, 8.1, 20, 0]
  - [86, 10, 2.201905789549602, 2.9824971569634524, 0, 8600, 4, 7.8, 20, 0]
  - [87, 10, 1.6352013533698402, 2.596929453380667, 0, 8700, 4, 7.5, 20, 0]
  - [88, 10, 1.53986113221439, 2.706732553342575, 0, 8800, 6, 7.8, 20, 0]
  - [89, 10, 2.1619311544539026, 3.0910070636925107, 0, 8900, 5, 7.8, 20, 0]
  - [90, 10, 2.381592671378107, 3.4821006293900165, 0, 9000, 4, 7.5, 20, 0]
  - [91, 10, 1.7549509727087298, 2.786927932254856, 0, 9100, 6, 7.8, 20, 0]
  - [92, 10, 2.9887879241303477, 3.3716657030855663, 0, 9200, 6, 8.1, 20, 0]
  - [93, 10, 1.991866419053423, 2.865336648832682, 0, 9300, 8, 8.4, 20, 0]
  - [94, 10, 1.9447993814924707, 2.877905236422988, 0, 9400, 6, 8.700000000000001, 20, 0]
  - [95, 10, 1.7382812443060471, 2.6390176069124887, 0, 9500, 3, 8.4, 20, 0]
  - [96, 10, 1.3301763291156947, 2.4437509202662984, 0, 9600, 5, 8.4, 20, 0]
  - [97, 10, 1.622956870852548, 2.643633012041947, 0, 9700, 5, 8.4, 20, 0]
  - [98, 10, 1.8190388814266325, 2.8156644270245867, 0, 9800, 4, 8.1, 20, 0]
  - [99, 10, 1.7857613172035551, 2.8658256268204587, 0, 9900, 1, 7.8, 20, 0]
# checksum 756948309492c682
