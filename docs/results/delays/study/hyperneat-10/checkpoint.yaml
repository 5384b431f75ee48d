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

rng: 3328779276981245209 7039542715957386902 16639956079220756868 15122272455677715211 7971264691780723058 7252268911651255945 4704294925987086528 15917729687796087800 8816026258036275807 6780732264705039978 1898755989100321189 8896213926403165525 5075856433826646887 298684695961042436 5562289727771779433 10415180534451352337 11865202598071261767 12332341544626974169 12581391257293364659 11620262442963758740 5892726805132566050 6585445432442518566 18275010006703219302 9599846514431048278 15911867809882264104 14788992992068034045 8029952310318781221 1830095914500994102 11656176448077905583 18059490431316464808 11737999741633026492 6689522881938495770 17561636062531869672 11676687465220532483 3798325102458645132 12730771558553004322 7146027615876259169 7757731326101013109 7604766907832639653 8323691724112249052 654867769595701298 11821545018190598143 9415773579033144365 10942160250900645765 6905368060545171212 5263508672901655673 17817855397945567205 17969238063703097915 17567193440200559276 8801676742558240459 3636016208356720039 13773145264891887665 10123966039932300526 15753401579826819461 6685481331951066959 682014499382475627 562850445020811932 15932029822503730724 12769867276833869418 14006801873690687609 8003778784746436474 3211482056949522190 13049949776548958572 1116910701582458620 2235191192501572533 13919618218567248313 9379482703721100122 12397717305528931815 15583081790250688857 11069874987475057034 4062240724195817681 3758840261209153614 7993625606933147336 16668479745028871162 10440782478222844936 357156527273740854 11037538408498991222 5167339898156579662 6980643399958037784 8346181673623574407 17687273795806430652 7425267365959175817 15250836053231468039 7436968557912441705 18355246473116729566 10780000631068648307 17665136358030044992 3614247202356030945 10911149494147285296 4885764928263538987 16643995848290399191 4179196942197972770 12598414841334779039 14563976850486409901 17989905017149922410 3877787627905887037 2220818244859481670 7195277855152986642 1859917955044873772 17163012044252624394 10009934480303606062 9608060449698149932 1274599473124636676 4265668223213668548 3480785688958103551 11596742458403612314 190113488667965430 17905633747258666047 1629085750243529133 348114886769854967 393915999139213060 12579910421989620280 11468570819539314811 15174295009033580305 5940740843572796282 9139702492276486519 17471271651014999863 9620464828412340577 282799228308803329 1717964257734368732 10894256429498459983 12502900696161022794 3163844014512668672 16296757265114965192 13455616059695156282 13392152175075812460 154558524513024800 14229233529185630113 9542414413205170446 4498835238927896208 6407912316982086747 10672209745566730168 9904321644034862848 6846073768952425781 18037533464365778290 6074784427051853197 7578689873511886283 4545900637215250403 15669354349856775432 14355378877493948876 17631114648080252539 4147416904188074983 6355507358792516351 10951928262087039057 16116942840483829345 10261582684476708561 8360379384296515494 12064712927156021883 7778212556968214976 15552808822767622321 16706082766348790550 6080882498622544726 12049634355030853535 11303938837724279043 13685128429518441418 12250108575571929091 8114596868428009155 15282710422969658896 7669897386105692460 11178600538974806190 9722104426282529625 15550217557642154252 1978088597438745983 10849008576103066950 6091066348958040302 17748683076514478929 791451224148586844 8388031751797544857 1152653144754522904 13255887442085657761 9745835193740516564 15918992688188194328 4712359013790055509 5503982706109645621 7844714207245550614 13308143539818232258 2380556540608061339 11539671428924356022 6650895277936694269 15908366318224965044 14262164204844397183 385702563894495834 7430411825740134420 11023947322305048049 16916430342157446063 17698387748654328998 18321478307172160787 13861253029899451942 14038172252628302513 15891836267033449997 1635450105739682364 3516501858792623168 6745062587566782736 2185204543240027984 6560122721932654878 6657995347701546662 9590453216138723662 14575818940269460728 17447129645705603553 11156980200651223964 12839486719502468926 16025123516495849389 12045743865924954325 3273241102264296538 5984168214845683230 10683680068978943537 2489917204926139746 7837548852046426545 7839350476232885192 5732046457520734997 14366770102539592790 16661215645069696446 15986097634225764806 3213244918997121454 11339368147725342326 9423186361805290778 18341453843640534094 15601817244032974074 229585175687273128 14295942805703276555 15362899274372203564 3591026253246615831 5200106072649136081 5953110089921121740 16032450686084907650 4054631535222281441 10396670746806423928 2156610779646615927 10012424569306492329 4404499757465734899 14799403664526101221 16882868063876782496 17708400532242926847 2557671372662390642 4515161327223175451 15421389245899044322 15940819963808689496 1492728480504482311 17035900363598408716 1084686384918515081 1337207233265413551 10400124429284880990 6459631638615733626 13421593216034032664 2043363850964810400 2972323333248606654 359570773195002134 15387445635921189941 3221203430534479359 951718760194829994 16357559828334602809 15594503712366879183 11448028271276682119 7859587475989699395 5224293293497426201 16992753627558627971 13520546521118384699 3654908208856239925 14435316318875385887 7815404521649891328 8615275124755123879 13361049143529984095 14647173443363064818 14593763205878964598 2626528842240689884 15412002973360101906 8504663540735915784 17113648567742177368 17521106242789012007 16287153633583350058 10229159373517068728 14438449272092381986 9474515375519518712 236831440561732063 614849860911374422 481360109830317985 4776567085521329233 13508861858573187885 8870635387431692238 4008052336097180748 15589239480108545880 2898041414661378720 1123624007597183150 16250748542825408482 14710815062654209553 7143337887905576588 15659189833874222104 14536152292515570609 12669139471238271003 2452961495571306590 4107864772703223471 14640343126421192055 1660597695047446509 4492228843940215658 12134017615526214258 5769810289794540822 11557895097077024516 9319895787120691992 9804543289622479704 5033850580359364035 2617378292407200505 2970336921701632133 95976791310403618 6452115708857574481 12756808270121958785 12732112612525615763 8693282724635488082 4972677187799715574 4267300555395073192 13549526924963468397 13650292822456988787 5023817990191938406 150
next_genome_id: 10100
next_species_id: 29
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [4, 9, 14], [4, 10, 16], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17]]
  splits: [[0, 5, 7], [3, 6, 8], [4, 5, 10], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3608007479482405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21699472698188133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5509987246823691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7025313878883748, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.885262006645504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5759989664311231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8828182737040031, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03152680221118215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7246920616316579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8271375790865436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5612921062132684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7496990218045466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27002035990266704, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2219940492507537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9938017176261362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5338072905542743, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6638166277074391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2951992298327433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37689870363871236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7547500776152387, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3264712603446416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2311691042082455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14250928472979474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.064504398857081, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03152680221118215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6000437315179099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269637702837377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47548567156276056, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1067831253990361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7993770070471782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7144344773147853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0109699545702184, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2403093714040631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6580892397363853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06600078719766889, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3409546716028808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44640857359804065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.275437728822405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5214365833023693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6881316531627504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7170424257377563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7595908416491054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.2798977647946845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2789571260799875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.525713080637449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5255532421315032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11848334932160554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07022828696772479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7144344773147853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1901757234525956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1596292414025844, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3144329757637808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.284985673717836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7579607767920956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0845438635228304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3755244295543725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.63377379292113, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3418193680889376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7398322804625557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5477243531740461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4162281106420519, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7560260405700321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.969563226523002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31804232185271486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8254777043864923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17990284559938874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10910558535926618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19960589793025585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03152680221118215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.687438741422605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34005842032658806, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8445180827537979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03152680221118215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.187309027209072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.247049719213673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2423796499813675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5195431674782803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9462211047581042, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.899876819602878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269637702837377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3499215982227704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7203603588302303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8419976938797902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16513924123260337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06617132074178311, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4826062083343508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31426309255734286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0823650172262336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6072523685545212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.070810721850596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14250928472979474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6301003285405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8722612608633269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.2798977647946845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8290030358008276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.266802435193299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5791872024560183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7163456973581956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2887996414230822, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.055320521652811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2583872206671022, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202019295459827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.892005458706229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.636282307826052, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.531904421476913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.553619482270892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5819283758041742, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5819647922331312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.737407451391287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202019295459827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.003922874946617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7295790647884064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269637702837377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8056860325191799, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5220184170074744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.091560443600778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9522635819249559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8422555300432921, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45954397189176965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.030764023410649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6154510702418294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.673055458625449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5897640660245758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5951251534774852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.931068675250186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3917869185796166, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1540307880360448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4046116133361015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5501139839633873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.690292928617012, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.056761561550982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.832713748004307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.403334222103923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2426636181780468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2619217327277803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7495239453897633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33234313250247083, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4162375407688335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4638541685188853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3718185979260309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6538289083818958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.534062697464503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.01004355935790506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4578523090850197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6442284648633287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8640612158978378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4277972989821635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4691352446883927, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3402071058593852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2734453484272614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5195431674782803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6735168345755982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6108724790719693, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.341377775074563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2083399190965718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3144329757637808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5889285537443449, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9770962028015823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.82260064428392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.565799257861847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7851827831213061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.059921465830789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.950927097676101, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3574831026805825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5741040517696672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5234761808891333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4450209609194906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7495239453897633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20672035314873338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.701530944046036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.21628737842369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4860999365581513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.936198363028682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.518511705896588, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5827647567153057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4959900372321897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.178022663690102, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7203603588302303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7170424257377563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7942096144500348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2501806977942738, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.805292838347442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7170424257377563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0823128220141824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.219825291290116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.855493663787653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3346719424194327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.093122085988172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3744858609376167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.841220921622417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7503974950204859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4659583942731134, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4695177912639723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9931651454426014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2769231847987047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3732565947319985, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3141338275523724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1327570846016455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5254418883110009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4872496359107762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05469842043410722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0474209172766535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.230969027495585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5260654001981315, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17755865068576449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.770370687035598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11860751079042642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5847771737055283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.9182095733784186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27206721674825085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.11595832959241, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5389246627618985, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3089521042183614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8164506042044656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7144344773147853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7444677308196717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.108018361774043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0218623609197417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25914387954330187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.66704764613884, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1323566658261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5446107760887826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7487512756964869, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3372943547736568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6720244674867435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6706406627886047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.924948899863009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1834301877981837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6801103957778883, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8710323969172845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.014033408417229672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.059921465830789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2265617600120553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7203603588302303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13714730170186135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7170424257377563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.75236531066996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38470151218986026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5744025279023663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7144344773147853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.776199153088898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06245915534245294, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.525986526165723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38056385700672524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5195431674782803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4167081271615634, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6726048230729305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3144329757637808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9770962028015823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5197790611910653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10065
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17763776137303866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.923663937288857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39188601965951053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9163565829955225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2256486796569246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8838619322269987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4064784221623414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4401838383253986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37920739957332594, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0502167369835353, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9770962028015823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.045914014527373315, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.384724592931585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.885583121914384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3666933637862857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.2798977647946845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.377266896078023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8087860615259186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1678098286897094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6497903205608833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9408115534717156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5175578858278511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3608007479482405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.885583121914384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.808460416246394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.2163947819722365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5509987246823691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5779718896060955, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.179002759847634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.411855680012962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.45848770596511956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6846114018539513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3422206333456654, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11092728018747033, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9336225603299456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8337067061384411, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.180909499554855, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4469565199174299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.534062697464503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4061594000578086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.480624490062167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42097022550404306, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2942759255480465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5959799890461328, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5897640660245758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24369342109012648, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5059929724505383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.479844981909802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2063936235910877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6311042031881247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9970041714468896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7198353647954304, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.059921465830789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10544405314527613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4565116700131142, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1681442288003565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05932778110183545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.2743726945918117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6457177587271399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3499215982227704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.441705405487201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5612921062132684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8548747606936848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20766672964075517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4583429747970413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1373379047622565, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.486080963996148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.425789293501336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.120682895782847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9388354785520272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8993918459322929, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6655777521019821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40222825615719743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7495239453897633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5438587608146477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3372943547736568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.162446543636874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7642506559444647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6160899525956205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6457490015630034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.990995991098993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.953331673941262, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3388683645128792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8341792171988643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.545540546850025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39021019828565384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3608007479482405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.885583121914384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36813593698357394, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7022206819061859, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7495239453897633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9676634243305078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9106985289407505, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9140408562301043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5251190618757855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3372943547736568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4360347739956376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7766055116564243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6364424389733188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2561681601216326, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31291043032147037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4800650097041151, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.402301785525045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.784670769701187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.16304040443231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07490701768649502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6741556744932784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8511436226334574, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1258794999011905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3372943547736568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.534062697464503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9412626478667736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.09882937446845663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.118686174716531, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26793095035751735, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7595544041536038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7498607059920621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7498881146921612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7022206819061859, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4436557696019187, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34983833918265206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3798304703777715, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3144329757637808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7733373664810677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032211831762472956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.379217859737463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7854239443407842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.554196243233161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27145018244197266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8040584709121312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7696225107023604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4821238757033646, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3809114298475514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46811754569562214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7133311555999757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.804921549119836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46397425341421816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1007666788186699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2184497155713876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18814864644246543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1877469305663868, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.171749129329976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202019295459827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5481744752378366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032211831762472956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269637702837377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2346902156935826, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202019295459827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.105682370517498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9834338605307669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9870482485296725, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6165441496229985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08890329717361894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7367075983560285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.404477976238491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6301003285405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.125925606847625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8175684993357897, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5702935547767087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.456070276265974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
species:
  - id: 0
    best_fitness: 4.489904405745352
    last_improved: 62
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10015, 10016, 10017, 10018, 10019, 10020, 10022, 10023, 10024, 10025, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098]
    representative:
      id: 9941
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7624893825729148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.1196255741225563, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4552686238420607, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8683476670621788, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 28
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10014, 10021, 10026, 10069, 10088, 10097, 10099]
    representative:
      id: 10014
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0845438635228304, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.3755244295543725, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.63377379292113, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.3418193680889376, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
champion:
  fitness: 4.489904405745352
  generation: 62
  genome:
    id: 6294
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
history:
  - [0, 2.253407752327918e-228, 2.253407752327918e-230, 0, 0, 39, 1, 6, 10, 0]
  - [1, 1.529560954597818e-62, 1.529560954597818e-64, 1.5218939341136378e-63, 0, 172, 1, 6, 10, 0]
  - [2, 1.529560954597818e-62, 3.059121909195636e-64, 2.1413853364369428e-63, 0, 200, 1, 6, 10, 0]
  - [3, 1.529560954597818e-62, 3.059121909195636e-64, 2.1413853364369428e-63, 0, 300, 1, 6, 10, 0]
  - [4, 1.529560954597818e-62, 1.529560954597818e-64, 1.521893934113637e-63, 0, 400, 1, 6, 10, 0]
  - [5, 2.51485484787539e-43, 2.5148548478773554e-45, 2.5022489797826726e-44, 0, 582, 1, 6, 10, 0]
  - [6, 2.51485484787539e-43, 5.02970969575078e-45, 3.520796787025554e-44, 0, 600, 1, 6, 10, 0]
  - [7, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 700, 1, 6, 10, 0]
  - [8, 2.51485484787539e-43, 2.514854847914757e-45, 2.502248979782291e-44, 0, 800, 2, 6, 10, 0]
  - [9, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 900, 1, 6, 10, 0]
  - [10, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1000, 1, 6, 10, 0]
  - [11, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1100, 1, 6, 10, 0]
  - [12, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1200, 1, 6, 10, 0]
  - [13, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1400, 2, 6, 10.01, 0.04]
  - [15, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1500, 1, 6, 10, 0]
  - [16, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1600, 2, 6, 10, 0]
  - [17, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1700, 1, 6, 10, 0]
  - [18, 1.706643433878471e-32, 1.7066434339036196e-34, 1.6980887763293285e-33, 0, 1896, 1, 6, 10, 0]
  - [19, 1.706643433878471e-32, 1.706643433878471e-34, 1.6980887763295844e-33, 0, 1900, 1, 6, 10, 0]
  - [20, 1.706643433878471e-32, 1.706643433878471e-34, 1.6980887763295844e-33, 0, 2000, 1, 6, 10, 0]
  - [21, 1.0026802462010422, 0.010026802462010423, 0.09976542484050083, 0, 2141, 1, 6, 10, 0]
  - [22, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2300, 2, 6, 10, 0]
  - [24, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2400, 2, 6, 10, 0]
  - [25, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2500, 1, 6, 10, 0]
  - [26, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2600, 1, 6, 10, 0]
  - [27, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2700, 1, 6, 10, 0]
  - [28, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2800, 2, 6, 10, 0]
  - [29, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2900, 1, 6, 10, 0]
  - [30, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3000, 2, 6, 10, 0]
  - [31, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3100, 2, 6, 10, 0]
  - [32, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3200, 1, 6, 10, 0]
  - [33, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3300, 1, 6, 10, 0]
  - [34, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3400, 2, 6, 10, 0]
  - [35, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3600, 2, 6, 10, 0]
  - [37, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3700, 1, 6, 10, 0]
  - [38, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3800, 1, 6, 10, 0]
  - [39, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3900, 2, 6, 10, 0]
  - [40, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4000, 2, 6, 10, 0]
  - [41, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4100, 1, 6, 10, 0]
  - [42, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4200, 2, 6, 10, 0]
  - [43, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4300, 1, 6, 10, 0]
  - [44, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4400, 3, 6, 10, 0]
  - [45, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4500, 2, 6, 10, 0]
  - [46, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4600, 1, 6, 10.01, 0.01]
  - [47, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4700, 1, 6, 10, 0]
  - [48, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4800, 1, 6, 10, 0]
  - [49, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4900, 1, 6, 10, 0]
  - [50, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5000, 2, 6, 10, 0]
  - [51, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5100, 2, 6, 10, 0]
  - [52, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5200, 1, 6, 10, 0]
  - [53, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5300, 1, 6, 10, 0]
  - [54, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5400, 1, 6, 10, 0]
  - [55, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5500, 1, 6, 10, 0]
  - [56, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5600, 2, 6, 10, 0]
  - [57, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5700, 2, 6, 10, 0]
  - [58, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5800, 1, 6, 10, 0]
  - [59, 1.0026802462010422, 0.010026802580150842, 0.09976542482862752, 0, 5900, 1, 6, 10, 0]
  - [60, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 6000, 1, 6, 10, 0]
  - [61, 1.0026802462010422, 0.01720574022845913, 0.12211205513732337, 0, 6100, 1, 6, 10, 0]
  - [62, 4.489904405745352, 0.054925846519465533, 0.4567595033194746, 0, 6294, 1, 6, 10, 0]
  - [63, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6300, 1, 6, 10, 0]
  - [64, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6400, 1, 6, 10, 0]
  - [65, 4.489904405745352, 0.05049042702000564, 0.44963261542068433, 0, 6500, 1, 6, 10, 0]
  - [66, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6600, 1, 6, 10, 0]
  - [67, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6700, 1, 6, 10, 0]
  - [68, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6800, 1, 6, 10, 0]
  - [69, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6900, 1, 6, 10, 0]
  - [70, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7000, 1, 6, 10, 0]
  - [71, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7100, 1, 6, 10, 0]
  - [72, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7200, 3, 6, 10, 0]
  - [73, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7300, 1, 6, 10, 0]
  - [74, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7400, 1, 6, 10, 0]
  - [75, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7500, 1, 6, 10, 0]
  - [76, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7600, 2, 6, 10, 0]
  - [77, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7700, 3, 6, 10, 0]
  - [78, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7800, 2, 6, 10, 0]
  - [79, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7900, 1, 6, 10, 0]
  - [80, 4.489904405745352, 0.04489904481964209, 0.4467398476760264, 0, 8000, 1, 6, 10, 0]
  - [81, 4.489904405745352, 0.044899122484855176, 0.44673983987106014, 0, 8100, 1, 6, 10, 0]
  - [82, 4.489904405745352, 0.04489904405745391, 0.4467398477526292, 0, 8200, 1, 6, 10, 0]
  - [83, 4.489904405745352, 0.04489904405745391, 0.4467398477526292, 0, 8300, 2, 6, 10, 0]
  - [84, 4.489904405745352, 0.04489904405745684, 0.4467398477526286, 0, 8400, 3, 6, 10, 0]
  - [85, 4.489904405745352, 0.04489904405745844, 0.44673984775262837, 0, 8500, 1, 6, 10, 0]
  - [86, 4.489904405745352, 0.044899044135417183, 0.4467398477447952, 0, 8600, 2, 6, 10, 0]
  - [87, 4.489904405745352, 0.053267565568247764, 0.4536037012387309, 0, 8700, 1, 6, 10, 0]
  - [88, 4.489904405745352, 0.04494639903056233, 0.4467353368498702, 0, 8800, 2, 6, 10, 0]
  - [89, 4.489904405745352, 0.045197241163155405, 0.44671972868729676, 0, 8900, 1, 6, 10, 0]
  - [90, 4.489904405745352, 0.060188285610831345, 0.47047409783142746, 0, 9000, 1, 6, 10, 0]
  - [91, 4.489904405745352, 0.05289092683630204, 0.45294686482778473, 0, 9100, 2, 6, 10, 0]
  - [92, 4.489904405745352, 0.046221977690557824, 0.4468007443437615, 0, 9200, 1, 6, 10, 0]
  - [93, 4.489904405745352, 0.044899060687298806, 0.44673984608129885, 0, 9300, 1, 6, 10, 0]
  - [94, 4.489904405745352, 0.04490247628365208, 0.44673950388587413, 0, 9400, 1, 6, 10, 0]
  - [95, 4.489904405745352, 0.05325740446805959, 0.45266990867538465, 0, 9500, 2, 6, 10, 0]
  - [96, 4.489904405745352, 0.044966801569907774, 0.4467334721823154, 0, 9600, 1, 6, 10, 0]
  - [97, 4.489904405745352, 0.06709034065285222, 0.49631551367792054, 0, 9700, 1, 6, 10, 0]
  - [98, 4.489904405745352, 0.04489917658420462, 0.4467398344351357, 0, 9800, 1, 6, 10, 0]
  - [99, 4.489904405745352, 0.04501128867491884, 0.4467299626223173, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 12fe0e17da893402
