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

rng: 15589138024774965541 2668207060627819173 16926217292840445599 7698457305429916667 17375277164835515822 13679379480876130049 18312935220620551490 11278512028391963109 6656758404158751677 11288390199405087113 973758004626176297 8750609001843768938 1159951488774983229 2901436840026893157 6506637229353658723 14993981350507358280 11580599236737303828 4822464889169539695 2209594758309745458 5612413528188930110 6954316195449193438 13459768624291027186 9233748124737866543 3038452610109688282 10047728078093778012 14589617365850191399 15736846119853663830 13626995082598945051 2680788356831005082 5102106136435364508 905420584101173443 7636510738211666628 15662965773179771454 2419781311927412526 12229309366289390970 10239051473708107656 13210584641110298263 4727685859863890357 17009231249224338441 17280131731460105496 2549828715171436411 7481796021228040690 10949175562346212837 9123240687468073417 4791595404620504938 9307446279272962947 10703807515370079995 5774504950221015484 17392165697648796725 1499744237309119551 6868209620397122658 7381013793102347381 8631458699718010623 10477361062398006505 12701508109521150769 16842221395228123836 1809352841604581223 816039942005871584 10610580287070042442 36620391803275521 9789403350752062592 16626029701936352411 17717596531232608488 9923624372626808136 3753755593856186524 1460924050183914984 6657865573177488257 4473587108416086510 11328719465611413199 12383069429780115933 11297353514400361160 16609285352139449883 6126963314606306987 12102951447222637232 11133871055799071206 18116456344090551873 12997995026067077458 12237915037080962861 3933137415265720071 4747896208613165153 4152313809225708022 3968246977830050853 12070749639393174199 8692343057463001654 6862175148347066038 16244954561536699332 4188764090653758643 17487601221095173964 13693872445172201308 2748615512654893588 1465018380745641254 11658093132019426757 17961040898185987959 14913355947846562837 572942444878818372 14974310172917512570 7774705443628135615 6438875727990584315 7210103471613776600 1876225638684956243 16521440615974439135 16338242011890042551 14496569116761245858 13399746569753871191 3013172316833589934 4132250089848084609 14434377600043325075 17286843411379778494 9493558330204711720 4446764017668243682 10192683183343695585 3150298074034988331 1512794805691899590 16130118197795502431 2726143849396832516 15804615076635607906 11490961743906726623 3162406946587208219 11545965769363876952 17995766413530361059 8640414133491154939 5035217487662563006 6389767983888467893 18185434575554604207 11777347651335976345 9923956196347866868 2399808793061538377 15536733385835407450 16383125388714132399 5195239513079955101 4462629292798485603 2331542705985698573 17782938383254195189 11980785027435250185 115843894083957418 14135295780814401902 13209704078772326286 7110657842793707215 9122752436572305090 12196664031837225436 2370300020296900432 11380154690028264802 6731101739457142619 1732619372388925562 13091329021571023014 553264389909561539 6414936586693816165 5620454798552485758 5223230351537187861 12489704680038664077 6000877801977853366 11991403660194041212 13789771832520594222 9548798328539610612 3987429983257510822 15815289437114204264 9676710696966620509 13648318572251217975 5926412142020569294 13285349361158901872 6916459358463510339 11348460913529439198 4560194256496613101 2264032466932562228 3522446419360474175 1044698122054889967 12085523097145068979 16132795687679980400 8986038112115357550 16110530062691637798 16105168233035287055 3084281509210344205 4386524157810245557 10399487368483730314 834570879933549046 12102548571108145283 13368642185548703212 11059147025109034214 2563848796190706787 12812145916375737740 4373380793323606674 14542738955038331855 2976662193398261136 13643215894807763931 9958119864339715558 8040991175088536863 4042996566594380896 15619766608857164358 4993209433614134628 13930801321409519138 14270253388709092674 16687647524281727907 17598732504537441429 12446421175232199936 2778689737500457499 16379054749374335454 13813135543722369407 9392997016224187756 13952292018666250874 17453781817941187978 2086015810025941908 690085753988158440 12378228797495186114 4840503936946014691 16598820800465029960 7359875551013812985 7834770584968034068 16868292627210643423 4252155013296131266 12768768332001134396 5009461470430351491 7486339711294944904 12349324631649724366 2092136028544523546 2135513963810487886 5782936481739417604 10611210835335405864 555491972645313295 7287255700557464011 13962552485887052963 11275431148337686273 6205482737583494877 11051337884337617314 17510727897728405498 6364980458088968377 12151572839792145914 11857230657137234944 2488694499273362679 16608782394172189811 12727497684318942022 14662592423803159997 12664717304227285397 1945848441064054613 2355976543485106226 560233044918494670 666281878417950942 17327621377145824808 4134378467178087769 18332119732764152205 2878986116372568310 15465256863417822324 1032864827639025551 11504084823929874826 4732808950928972446 4050592353746453565 9925605855460188451 2156862283433333339 16450941700650827036 13329114108497105809 1347379682967760201 2871459892816749418 49638550174800347 12322477789858399936 14061820400268600590 11649826303320149105 7214702895183318431 18032257999185071223 15525801575378136776 7505255099990241807 12511615131229693995 8806939553550164114 2202549391172220646 13488223451723421413 3205852797399211388 9226766320627904686 153848148275290018 12031649478822770095 16385838153838038327 6796204412119122744 12130636826485098502 16800229877918348945 15620499382429283561 15792263842550460201 2549075845921986968 3157046966001861658 4298844804660836986 781626126223469990 5396794613058708154 9455625421859410261 10404507719246510280 1822538090854478922 1541913249576754085 16285742339932914169 5063336025876681588 2537306497933945260 10821585223971244325 13778902878412978078 7156892075575905092 16957280313593920258 17395072820566603 15430486679241997811 7995904623518008372 13827987314815159167 1471422566459988861 6626805621168492756 12230954940233383055 18138775701315333747 2289391934697368934 7650613141734766739 4040145745959702170 4483970859471349344 4200312225366472300 1362084373572225633 4788504424936568464 480725018121744424 11517018160690409390 10417604540311474610 3127999218242013608 8078157582180276476 13336285314370376426 15090639551957945332 3238826096427767059 220
next_genome_id: 10000
next_species_id: 156
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 6, 23], [11, 5, 25], [12, 7, 27], [13, 7, 29], [14, 8, 31]]
  splits: [[0, 7, 13], [0, 8, 14], [1, 5, 11], [2, 5, 9], [2, 6, 10], [3, 7, 12]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7214346827789186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7470832937232254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4572496858757158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3764483272303274, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2066118443437468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1927694665503612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1087088610449833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17849344318067367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1907772460718111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.726194203080794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1577055852861227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7790399244359436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4844813684571032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515118844950359, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4798007890475993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6074101959751174, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8082938804142972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4572496858757158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5354323516738206, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155257294970107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.234330778638346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1287192874518786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9468806113834392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7112801855907156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4508638573642211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11175443911841021, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5571873324343337, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5762376599654726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.603976408541305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3850189119489643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7921884649539233, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6742902907721198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.46730468661176133, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6683512922200012, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5733190787505869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9149990068496329, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8897640427693538, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7470832937232254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1926742488787643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6866000846777534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6032207371275624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1035100500926251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5507550960163403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3067314523683198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7214346827789186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1439204786494483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1006957174156522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08579725671430005, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3427673674618372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9566086267331927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.525830183423625, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6874016686591209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3485649104229425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13984698428132447, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4988530460076757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5861016093435717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15443773077464784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3956330563602024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.312304898956371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7091795138936231, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.28561103546349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15111655625324094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3913503372949174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.569139706346772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4438601565079838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8606390158149317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6485808963392964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.449495486246571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5941314730589147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2366965760785813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3961010283310205, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5028497637932068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.381957549370415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3440148939888993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4719824331783068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41899124056461756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8809344450269356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
      - {id: 14, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5672681207513305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1346527040958403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3847619458024565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36225503132777326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.258538718997169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.009778150988576234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20908195110994515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2763432220464943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6234724914610047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7212435504615597, enabled: false}
      - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8511826616119678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1665959727406676, enabled: true}
      - {innovation: 30, source: 0, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 8, weight: -0.7212435504615597, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5861016093435717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7833225383692828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.029680282165807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.312304898956371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.28561103546349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2537343119614407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1558537427840674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9200472698775825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8606390158149317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9790582570355504, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2732240932226517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25312614074773193, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9933312455542833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1990897846969304, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1721298454374443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8999917995520426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6188810861863396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5978978820908667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9733258071882205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1558537427840674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9946815504671032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9200472698775825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7979688845794938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0557090586650735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5440550201952306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0666016021032414, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18157105003138246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4262262461299018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0529105116814383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.016017168009527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6087236357540439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.158564198652323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5183453212140984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5327856352783632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4270174952706422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0306521212749447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8809149975750806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7424192588688339, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0902915491500647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0277435198971645, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4834331449266793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.096915018517575, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5861016093435717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8999917995520426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23702816473679317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.364270653724341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.068471519975543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.28561103546349, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15111655625324094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1558537427840674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9200472698775825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8606390158149317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.008164477881617956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0557090586650735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3903291250295031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3281653416936383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.583235696701859, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7272386674863744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8999917995520426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6125937079058652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.029680282165807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.272309305800876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8203765328778592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1250789542642314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15111655625324094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1558537427840674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.808815950160183, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8606390158149317, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5791186866789331, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4493816119548123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.757565183362626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3903291250295031, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2366965760785813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1187548774230556, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2829681266195924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15832670852621267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.898729976822867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8217599186963978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255229538736508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14272327688831715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42938674537676025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.541806989711463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.074904194087475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5746147358622045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7524456754630924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8512233036853245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28153598008865843, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9808438096384775, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0248059552866193, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.288140283959639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6059975708397793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.553746581422342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5014737003118206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8908720395277786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3105083429424307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4923275241655494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.387703836716939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6376733818200353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1735894142268224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03282573421342838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.510683308024376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9433880205721483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1890931097317724, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36525097106496573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6039644411297647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16067951478761333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2158399091900054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.811902574856158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0029325353902845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33257230834601187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1601587464824785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9458058487988918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1263343461179951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5320285747334035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6490162325843034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6547292887839231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3399482546496593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8369847815753522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.600124493723758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4954376352499269, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2574003627378834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13214774440213548, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6232804973556576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.412157877105938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3235318381433396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1847878434541999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6376733818200353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9316222216944055, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3701456467908569, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9271450041448162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6059975708397793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.553746581422342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6232804973556576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4836118236726922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33257230834601187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0322198833480563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06092725061592286, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7684311159184523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03282573421342838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.510683308024376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1890931097317724, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36525097106496573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.600124493723758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06374994726004435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3750422711934522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3590384678428686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0029325353902845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45651331239544796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7482332636553903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5783242276175797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5320285747334035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8635206378101494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6404172737761835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9955163936951844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.936075265815792, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.058190292911878994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6059975708397793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.982928503275103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35593760317340456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5551052040176527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8908720395277786, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.412157877105938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.124134363032494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4923275241655494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.248435591861354, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1263343461179951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6376733818200353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.559608727723642, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6547292887839231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17710610687048425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.600124493723758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5607754348375354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.745262511434924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6232804973556576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0410341029096168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33257230834601187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5783242276175797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0322198833480563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5320285747334035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.4298263268419755, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11517791630406604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2313234254302983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3875481871516688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11533213905768569, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5338458979892615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49726007471825406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0029325353902845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5801809034458155, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.555939374066386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.005567557661008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1890931097317724, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8323129625964565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9271450041448162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4884406322953403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8885927274807983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5014737003118206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46934711554089026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4269716061243605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6232804973556576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0410341029096168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.128384121408899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31699421997933686, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3353253937180514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0322198833480563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6218936693749275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6862081571446865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8404967172718044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9433880205721483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17187612889366044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7561992927294057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.020805933145192745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06374994726004435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2250022663174942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.93571889562339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0932119568021204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5707321586503562, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7946479094668224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5783242276175797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5320285747334035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40634437145568253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9955163936951844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9802780321158567, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21630455461517611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9755214676881474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3514600043897307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8644792590024355, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5906188104311064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3061681550581508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.938434513920003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5453844680384758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.064957100162696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7559817824864994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9319561262311986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8816290408709826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.400041508639847, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2829681266195924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015252383034369751, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.898729976822867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0491115476989568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9667117357613333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1484530746056003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8246687527611345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4472979687419976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2814270838429815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2284711327341643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9650999895689671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9065023290908578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2845826659029107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7038640033178097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7486086291516674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6874325533220722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8512233036853245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3185350923609196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4665662669149798, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6811907647538147, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36525097106496573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6144947056180008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8749133089554215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.118108893037395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06374994726004435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3190731992999777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0231948954899446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.709750281543283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0029325353902845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7468279047890931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2047163152441693, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5783242276175797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49665447933115203, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6451917107352233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9829316894988027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5255695414701292, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9660865667198766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9955163936951844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45458129031268635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0759545972267609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6059975708397793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.553746581422342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7620229868451561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.412157877105938, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2489203145090104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4923275241655494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0295817363757351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7684311159184523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.03282573421342838, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.510683308024376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.403820744171989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1890931097317724, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7081059190098922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1671594071091913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0858452157459517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03759777235612627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3992669125651105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4563071374444674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43240523085566474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7000312890161515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5727211229670236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9153258653906753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33051615059931244, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7836376079937045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4445819150884869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08973977061765392, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.277356144561838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3036564341985977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7722494045945747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.217316068334031, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2981883556053644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2093906515156614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19934667291975444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3561362867592872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4133444451236028, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.870062457299486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7575588261047481, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7971708591384414, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7106977001485226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8374103982815383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06922993459162527, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8959401460822425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19902355294586654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.277356144561838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.592934646071564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5651403058575029, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3355618392878892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364599155985486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2955857260264587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2749193470565582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.698786736926057, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9153258653906753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0971310317377589, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8771748155270176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.870062457299486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.40447480302069344, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6864137492481052, enabled: true}
  - id: 9939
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.867868917391133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7081059190098922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9365730228302723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9153258653906753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024699037293605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7383284982565843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.146912875059861, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.31038782659493647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.32933657557726115, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26478863674966185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36133638007968344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0266473157984937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8517395450347295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29669533271566806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21493835453971522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5727211229670236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1859867004722907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08562455151050624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.6130869344259935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14563129760655807, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.277356144561838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03759777235612627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9642781383874888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47829283531646505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9811893997225072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5391129186050145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.819305092055653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37170279004662576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33300994135605655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14007566255804704, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.269007768932982, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03759777235612627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0266473157984937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1382448783195885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4563071374444674, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9365730228302723, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0395428217677531, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5727211229670236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9153258653906753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4125303864481858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.36185294731929996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4231130981634634, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6037945639376125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.714741458019442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14007566255804704, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3647087868827805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5284117956686714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.415341501954283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9859335886619418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274198201627552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.364599155985486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2900630391656609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35113132034048616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.2093906515156614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9458982147376641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.19934667291975444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364331885292394, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5567377668906052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9540573499294033, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4787052564678398, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06206468561873846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.341206522258314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.600992635515131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2365425748781684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6865371161970146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.587420912318041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5427707378569562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39244119859705356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.351228562946582, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3008084199011237, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1671594071091913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02458009839383324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8367612469203439, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3394519451943071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1242402369354681, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5144154088389863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.055871104323241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1391149399093616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8446443180512926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5001125189104452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704002849257002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5610875006976994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1767063410845147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7525150349545333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6060708141823818, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1591755999771984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5437791422972882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1271772688379169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5170184998857046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4036636430482774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6580509543068872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5415785361097611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.402750145533977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.475837085793835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704002849257002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0768273600497444, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423427434145924, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7102284447526244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3142990226588518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9880138684175606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10835607170033126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6164871346085855, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11593563687454478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7954209737812712, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.760297830121009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.497389828371284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704002849257002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1217299815705797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1767063410845147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3063665620860068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6457076538867321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6060708141823818, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2075235211712364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5832072815931144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.760297830121009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8446443180512926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5992918999105061, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4453293642456007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22902669093638683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1767063410845147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6060708141823818, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6585846615413293, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21523124322366544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0623550821083338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1514072635233936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7698798995984353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.152141007914977, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6887328330594521, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10886629670143855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8465450431274467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7998948260343687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19018815435831815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.297008641025726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.218744026301553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3667738673588805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1521084030874966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.718563654935377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8409481344300769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3990290845634882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11827518757701813, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6440044221836142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8446443180512926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9205482577114714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9964949478604321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5610875006976994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1767063410845147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3174697170751646, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6060708141823818, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6160209976055313, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.297736498237975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.14147863535979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8446443180512926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5001125189104452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9999535716155037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3105951621745022, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5610875006976994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.272034095330907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.2038554833756336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3028917197122598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7641392281215844, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5164735213617384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.10085560359229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14323788265128612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7331629896884997, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5001125189104452, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.860175725277098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2261770768859337, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45491240677233036, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3136306982653718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.868100283045597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4197163938367323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.439800887139859, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5389066656536574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3704002849257002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9016592987304448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1203995743674473, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5610875006976994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.549504840978478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.830399035905429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48195888890093447, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47369551143934163, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17435183235096186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6060708141823818, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2359203944751465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16735445939491578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1929962055903793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.76515213509992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24243486621341548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1328646400345153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08423787044254583, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05436989927028868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3710698521084494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3049852955917927, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9184668863576237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2475801021071831, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25766745369807564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1929962055903793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0549752125554899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24243486621341548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04562535214757635, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49300184115220047, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7433516127306365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.218105349446868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.02103643667626165, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0034108660270133, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.817449366188709, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0549752125554899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24243486621341548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3299655209933958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4418479542456146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1929962055903793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9082816044559865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0549752125554899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24243486621341548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5737495093382909, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6349937855941316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5573225283443749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27221443654183625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1023312262616343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5725500892797166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7728473683774558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.8462639402289716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7170443018733144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24243486621341548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.779440298562708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5733361189627323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28772310167718074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5605035386556434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5981206712611724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0012889889199443338, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5635613019354473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5904564289178926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207837964532446, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8210813530877054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8321065628152706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8722992422957128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5911298411594406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8848264193924928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5282501236186086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3163577805894167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5936092386295897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8695848646837359, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2197900352473754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22285479843112696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35446165712126954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5440300459018488, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09211960439740319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6099110133589247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46165875169211923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1225043582986904, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5644565855670519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.286023931803932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03174568126090682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.835429197982734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3048238839755744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1346775413232204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10964588384595775, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5211426124995968, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5214384407576451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3803171569586756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4776743524007382, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4227505320398872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4192348290585621, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2797705907661898, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07658840073768625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7816361375606748, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2471737829477347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2591554575118815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9895278044097745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7634257576210686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6594250546142926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5426044427605559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.392829489996637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28753161654445525, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.859293640059896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1856093283531193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5040410883427553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.506214571207365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.571268869894999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22769022619322637, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8113692259530403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6656354218272215, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9390909926346471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5215602048113218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5082555371349258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.058384879458150546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30393659949668245, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7036761148396152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9342056182057528, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1240177500119297, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4994728012166334, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47975331633839335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8804098719370118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8894934859052158, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08707328503360723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8409053503226729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30529874581129934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7972263812032678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8663966503698066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29767228232683673, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2899854730740251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5489622831991878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9445789027524715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9137995343417882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1955003040907406, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.652594261943249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2981083162179194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5900281553099407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20602213934458913, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3962499618325264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5620399292715916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3097991526238375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.2072764310597703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8208356019277582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18080820614820053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.18781466695587623, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7607297895140881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8100246823193498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3609534965484609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5061329729369335, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.033737945394441415, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.452797494882983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.349349168655249, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3384160295523372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6840647968300324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6447782693128192, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5452635104303551, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2772470629941144, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.109141247135312, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22650054705654177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.664714018381443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9318436740335515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.042153446174905185, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9818396097377013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4104556089949374, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11616149056470731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13745595277833045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07948321059838959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0145873002897243, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37792559557850713, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7182808423973586, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4381296809331725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.654673580507432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22859199730739027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8436478528715963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.06758872754868106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15918398225156816, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05148049484417963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.030959756895476698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.569468404866555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05929931328766691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7788547483209868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15750941376234656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.45574117419305066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9498022193087057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6189071682171857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49421656669480846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4863158348403187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0128872478633895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.531166522200823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173650018872683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3140348689838024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2479096879601834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29607569981975046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.616209886084929, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.1895658788621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7314327450484457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02237153413286451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1263959838605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.312729539658091, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2661295738506222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5885764816760555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6924506048456223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24543340818466164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5937560934595818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8596921569851638, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39425687448727653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6372500310123257, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.405370057440123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09983442055692504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2518675381306816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7368400368274797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6602971103545869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5690703401363245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9783322583021685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.34988867076463603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32737440629257414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1644194212552179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2742049467167011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9880510036057981, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05634535812565472, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.490514681524489, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014465764783296975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2310270960014735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8590401091289117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7193568692116706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.82190174947045, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5756526618298818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37111725958138864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5546249463704536, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17187794005508983, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27775427265390995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0580026043137494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2579909466365874, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6290215057737373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5940215755794886, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5253106616620644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16684721833269325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10214843657193995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9074935989889463, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7764965418060636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8524221676219276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02865314938607666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06478096987194659, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229878797971492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07686888608043607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9559861582897493, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1141961715857216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0027219749849048958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1407344848479626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4994042314431808, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.011543020589956, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12458112022075085, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36386114406092374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4287620562097999, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7761208179511223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.77380649087916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.014127804555342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42119601109995075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7177019818742236, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8441349352604827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.035535820818347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9233279524496938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.007831519978737544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3676090662517568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4317168729056229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20105003758070605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5421263669814951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9159970229159999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7235621248572236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3454917446273995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11120657572295811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8532306380052741, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6098965152659863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6719892200172062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5100523760117535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2542546457858763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.047304719231307, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04170661634903444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3408630781704458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9588870996750349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9443886156690255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5842012296998103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297372183059325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9521053109660682, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5577467043100259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9975898527138994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8286770332962262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0918217771019476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7662824506103489, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4648463097517162, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9044494279045301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0965475316570543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04050208618809803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.380930419428566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5381830431087051, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1520161546845444, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
species:
  - id: 118
    best_fitness: 10
    last_improved: 78
    created: 74
    members: [9900, 9901, 9902, 9903, 9906, 9907, 9908, 9957, 9958, 9959, 9960, 9961, 9962, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988]
    representative:
      id: 9800
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0705416457455392, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4348836784081143, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7214346827789186, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11924724701872802, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.330160446250467, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7470832937232254, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5129512960638438, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.443006024765808, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4572496858757158, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.871246935860072, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.42134790767746677, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.3122338751973801, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7522337798764431, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5285387346505698, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8111925307445438, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3580126272297635, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.609395418555307, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.29899853096495, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.15898989180025735, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3764483272303274, enabled: true}
  - id: 122
    best_fitness: 10
    last_improved: 89
    created: 75
    members: [9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918]
    representative:
      id: 9816
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.32683260968828687, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3979189520632863, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4928025875621486, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0009084336012821, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.924248226702661, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.956817409051309, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.057999378453912, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6801041488922803, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.34197161995063396, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8558802595769933, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.392294568139448, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7245626219455625, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1942583815982362, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7842856572108334, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.48737094952629056, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.608471029251736, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2666371447507492, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5197078226139764, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6209598859121486, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.3478949385143855, enabled: true}
  - id: 123
    best_fitness: 10
    last_improved: 88
    created: 76
    members: [9919, 9920, 9922, 9923, 9924, 9925, 9926, 9927, 9929, 9931, 9932, 9933]
    representative:
      id: 9861
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.936075265815792, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5131805791013164, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6059975708397793, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.553746581422342, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.218691703695885, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20361404956187346, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5961189741224229, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8908720395277786, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.412157877105938, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.02335800484437922, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.3235318381433396, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4923275241655494, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5576240067461284, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.46755206937937976, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6376733818200353, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.7684311159184523, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8455837450186715, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.043474084541338, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1890931097317724, enabled: true}
  - id: 135
    best_fitness: 10
    last_improved: 91
    created: 81
    members: [9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944]
    representative:
      id: 9837
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6760245783704328, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1241584032346719, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.002443334595915614, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9480195619317925, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4320609549362415, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.391300274404393, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2601884098042234, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7609612228772429, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9494892190100164, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.35083294048682506, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.2156351597058213, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.42168800941407636, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7375921903854407, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.19934667291975444, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5265826451010247, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4441525186238904, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.35641331053386965, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7479692408706784, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6988753674194308, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.14007566255804704, enabled: true}
  - id: 137
    best_fitness: 10
    last_improved: 89
    created: 88
    members: [9945, 9946, 9947, 9949, 9950, 9951, 9952, 9954, 9955, 9956]
    representative:
      id: 9841
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3860376357403215, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.987728660576012, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.562466316140629, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5001125189104452, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.281917568342395, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2246379688576927, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.42403386298389445, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3228489721886576, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.2011446195606603, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.5560374170211966, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.021986326891878183, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7641971576574507, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2334735072934479, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3040809973412569, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.06892509708453565, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.02879759390672304, enabled: true}
  - id: 150
    best_fitness: 8.375803246125079
    last_improved: 97
    created: 97
    members: [9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9891
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5230558147969234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8878396780707642, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7951099709581952, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4634811603127242, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.151631391730229, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.28658384125003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9355881820954689, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5644504771641379, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.11031047648338, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9178124074989126, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3887590962256886, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1926516161994778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8299262364588323, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.42350996293418774, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.947986699195528, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6914175278081984, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.29778158117144105, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.43490976764667366, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.47678506688663713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6345371722360718, enabled: true}
  - id: 153
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9904, 9905, 9909]
    representative:
      id: 9904
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0139177106424966, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.8302040153621484, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2547306765950594, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4844892548966031, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.439165984173578, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.04320183195364491, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1040723047429099, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.27389427469904004, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7678347931230415, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5409993134083342, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4694506341522127, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.43569902342332506, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11958762057765226, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9222296318089329, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6507094131130813, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.572832399596723, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2505480682603927, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.0471921563710835, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3887515461807902, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2728198736612273, enabled: true}
  - id: 154
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9921, 9928, 9930]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.36525097106496573, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.463546690974701, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6039644411297647, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.16067951478761333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.34231535665832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2158399091900054, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9420516644696268, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.811902574856158, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0029325353902845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.33257230834601187, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.1601587464824785, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.8851889858187425, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9458058487988918, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.1263343461179951, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5320285747334035, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.6490162325843034, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5089440087958728, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.6547292887839231, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3399482546496593, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4023213984951367, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9948, 9953]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3457719079759546, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7396065163451693, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.825224342401415, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5415785361097611, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.402750145533977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.475837085793835, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3704002849257002, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.0768273600497444, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8888773360856377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5423427434145924, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7102284447526244, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3142990226588518, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.9880138684175606, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.10835607170033126, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5716791214703238, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.4066048209499806, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.900335425342629, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6164871346085855, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.11593563687454478, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7954209737812712, enabled: true}
champion:
  fitness: 10
  generation: 6
  genome:
    id: 692
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0847442600965416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12306756685827097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3060042058531528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8573417953177059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18735833489725173, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5647010955421391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.203999407411577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42130465077275764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9202488720967745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6709608667981449, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19706124735332486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5139312584272133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4206092153554535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14224712665482137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2018258843164469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0591074119748667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2342853367191076, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6868015791900699, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0562289646075895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7142705331204418, enabled: true}
history:
  - [0, 2.0540035624625466, 0.02061167880367403, 0.20436452594905577, 0, 0, 3, 6, 20, 0]
  - [1, 3.0368116911284555, 0.08467146270377116, 0.4210937466795291, 0, 159, 7, 6, 20, 0]
  - [2, 3.0368116911284555, 0.19267348210107615, 0.5360828689799263, 0, 200, 6, 6, 20, 0]
  - [3, 8.32894891315426, 0.51009481902355, 1.3905331875478524, 0, 348, 5, 6, 20, 0]
  - [4, 8.32894891315426, 0.55903651595547, 1.477448945013768, 0, 400, 5, 6, 20, 0]
  - [5, 8.32894891315426, 0.8657583591474466, 1.8659574371589527, 0, 500, 5, 6, 20, 0]
  - [6, 10, 1.099671977016232, 2.3414299470719238, 0, 692, 5, 6, 20, 0]
  - [7, 10, 0.8813129676842338, 2.1030947509711106, 0, 700, 5, 6, 20, 0]
  - [8, 10, 1.0991486638303334, 2.3715699141207374, 0, 882, 7, 6, 20, 0]
  - [9, 10, 1.1872725295187039, 2.538522503428623, 0, 941, 7, 6, 20.01, 0.01]
  - [10, 10, 1.2323878580691758, 2.438523637129293, 0, 1020, 7, 6, 19.97, 0.01]
  - [11, 10, 1.4309198797183615, 2.5975452331329945, 0, 1147, 5, 6, 19.94, 0]
  - [12, 10, 1.1610267377270227, 2.310001440347902, 0, 1200, 9, 6, 19.96, 0]
  - [13, 10, 1.5200982774444765, 2.59205373586327, 0, 1313, 10, 6, 19.99, 0]
  - [14, 10, 1.3853932473462347, 2.427529247793931, 0, 1404, 10, 6, 20, 0]
  - [15, 10, 1.0409750145132235, 2.2124239635736176, 0, 1500, 11, 6, 20, 0]
  - [16, 10, 1.7270272304676357, 2.6663625635757007, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 2.0713700200181218, 2.8073661459213515, 0, 1700, 7, 6, 20, 0]
  - [18, 10, 1.515532405819198, 2.4176071680795626, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.9295845871756225, 2.750010102894683, 0, 1900, 10, 6, 20, 0]
  - [20, 10, 1.842801115916209, 2.6807197229505615, 0, 2000, 9, 6, 20, 0]
  - [21, 10, 2.150473821558011, 2.902475624942342, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 1.6903734911451875, 2.856711102697346, 0, 2200, 12, 6, 20, 0]
  - [23, 10, 1.8477256509902242, 2.7674454028716666, 0, 2300, 12, 6, 20, 0]
  - [24, 10, 1.8232350339879508, 2.9398299420952734, 0, 2400, 12, 6, 20, 0]
  - [25, 10, 2.2867559225468073, 3.390348664935378, 0, 2500, 12, 6, 20, 0]
  - [26, 10, 2.4233668295482262, 3.0693145276580505, 0, 2600, 11, 6, 20, 0]
  - [27, 10, 1.9628435646726967, 3.0044726015299736, 0, 2700, 10, 6, 20, 0]
  - [28, 10, 1.9624905914818676, 3.0355783706213844, 0, 2800, 12, 6, 20, 0]
  - [29, 10, 1.8576902731674696, 2.8385276581617713, 0, 2900, 11, 6, 20, 0]
  - [30, 10, 1.6887562330379435, 2.9951076557901, 0, 3000, 10, 6, 20, 0]
  - [31, 10, 2.559716151825744, 3.416672456710435, 0, 3100, 12, 6, 20, 0]
  - [32, 10, 2.1837104981733306, 3.2869526592152, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 1.964214017507763, 2.991868290158784, 0, 3300, 10, 6, 20, 0]
  - [34, 10, 2.48695898524707, 3.24151027746474, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.328984810278088, 3.1195435707133443, 0, 3509, 10, 6, 20, 0]
  - [36, 10, 2.376762748365831, 3.0271482740490656, 0, 3600, 10, 6, 20, 0]
  - [37, 10, 2.466212543995411, 3.2261874994341957, 0, 3729, 10, 6, 20, 0]
  - [38, 10, 2.4685750049759543, 3.2672384920771385, 0, 3800, 8, 6, 20, 0]
  - [39, 10, 2.454709520485727, 3.2269049992512415, 0, 3900, 12, 6, 20, 0]
  - [40, 10, 2.427107335420745, 3.180712978085882, 0, 4000, 12, 6, 20, 0]
  - [41, 10, 1.8318102070011344, 2.7047813161982788, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.0185333546200424, 2.980246323602136, 0, 4200, 10, 6, 20, 0]
  - [43, 10, 2.139760536890077, 3.1386314652303247, 0, 4300, 10, 6, 20, 0]
  - [44, 10, 1.883442547497183, 2.9674176169567996, 0, 4400, 11, 6, 20, 0]
  - [45, 10, 2.1442436608986344, 2.953661702388315, 0, 4500, 9, 6, 20, 0]
  - [46, 10, 1.7880889603400243, 2.905938513806139, 0, 4600, 10, 6, 20, 0]
  - [47, 10, 1.7021020576411479, 2.7571688634327174, 0, 4700, 10, 6, 20, 0]
  - [48, 10, 2.212393160139847, 3.2195326993243327, 0, 4800, 11, 6, 20, 0]
  - [49, 10, 2.0826177786045506, 3.2117782321430086, 0, 4900, 9, 6, 20, 0]
  - [50, 10, 1.9945334380980162, 3.0323026507994033, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.084687944969738, 3.1732157469717115, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.1568655155786765, 3.077309462457524, 0, 5200, 8, 6, 20, 0]
  - [53, 10, 2.249051933430665, 3.28662085654117, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.973717803609498, 3.097064202438161, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.0128946702669963, 3.1273604972920896, 0, 5500, 8, 6, 20, 0]
  - [56, 10, 2.625335527630993, 3.5170186431927184, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.2214101727076185, 3.367495220798587, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 1.8929358226267876, 2.9770923695872096, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.658459507259949, 2.8878831410763497, 0, 5900, 14, 6, 20, 0]
  - [60, 10, 2.781946731822546, 3.4315816423359315, 0, 6000, 11, 6, 20, 0]
  - [61, 10, 1.9548815589799682, 3.1799849670070914, 0, 6100, 12, 6, 20, 0]
  - [62, 10, 1.998625907958814, 2.9043420489172282, 0, 6200, 11, 6, 20.01, 0.01]
  - [63, 10, 2.5475794314949307, 3.205185639252176, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.0304667243025465, 3.049814923656425, 0, 6400, 9, 6, 20, 0]
  - [65, 10, 2.241412243944079, 3.246020955390271, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 2.0486040896287903, 3.1488495954502915, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 2.0086310787501542, 2.8791634786808538, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.2549583737404264, 3.2259442910219662, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.2881965460969984, 3.0683355040647755, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 2.2754582409070805, 2.9559436991645747, 0, 7000, 5, 6, 20, 0]
  - [71, 10, 2.2353757817141364, 2.863208868704308, 0, 7100, 4, 6, 20, 0]
  - [72, 10, 1.4993085545147056, 2.629219120779862, 0, 7200, 4, 6, 20, 0]
  - [73, 10, 1.6447907572121085, 2.534777988943857, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 1.4267463442458612, 2.239433082075384, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.0009419466727696, 2.477449399876697, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.6650773110313866, 2.4092037627280836, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.6644129831911056, 2.5448630948024573, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.4136812461839343, 2.218638821051182, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 2.00411868343243, 2.6247110502111446, 0, 7900, 9, 6, 20, 0]
  - [80, 10, 1.8073403590879784, 2.5815485845693047, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.7016743466751612, 2.647050234079516, 0, 8100, 11, 6, 20.01, 0.01]
  - [82, 10, 1.8767066430924628, 2.632491150183353, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.959899030533411, 2.6888685663154983, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 1.952148590637085, 2.8569051990214476, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 2.2049929358190217, 2.845609426054861, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 2.262620161759452, 2.9805617026092763, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.2922866521694205, 3.0366147536824184, 0, 8700, 7, 6, 20, 0]
  - [88, 10, 2.2863968291856063, 3.0838487795087626, 0, 8800, 8, 6, 20.01, 0.01]
  - [89, 10, 2.256193176034148, 2.8936405014929716, 0, 8900, 10, 6, 20, 0]
  - [90, 10, 2.063962953564005, 2.9851994055747393, 0, 9000, 7, 6, 20, 0]
  - [91, 10, 2.299277925113513, 3.280374673174223, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 2.724996902337997, 3.2683759273554536, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.3331429299651782, 3.2170648248596896, 0, 9300, 5, 6, 20.01, 0.01]
  - [94, 10, 2.380936582799662, 3.0894172215087576, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 2.138579440806938, 3.13829439070594, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.9192376857523417, 2.757755363289722, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 2.999066373207376, 3.5221834822021534, 0, 9700, 11, 6, 20, 0]
  - [98, 10, 2.4660618267917416, 3.2239256000679664, 0, 9800, 9, 6, 20, 0]
# checksum fnv1a64 4ebf574283c14c59
