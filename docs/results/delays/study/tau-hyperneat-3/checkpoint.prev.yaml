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

rng: 15476586027787409602 9915418655152398503 13800928088708031091 8964013798991871150 9948607291780888412 5828805434110633630 2077436217803747026 7555302163291159695 2471433730061435354 6968333460197970550 9530477791860857213 8561086206556218000 16229528290704849425 1878214067931642760 2957941446104357213 4188520029968389108 18409544710808801127 12577633240774386654 5239063028992040375 2306690488582990994 16066139737678420457 11433294607442824735 12409381698340408275 9586340581547924481 5246554427936229509 6374417277997390910 3504116446859028782 10411380682948423233 18043356593099770824 13801873807213617691 9639464479624661165 17989164681895165077 4625427710132154456 3222669658516347786 1004973091756419448 4611647089312561041 14550347351204699441 5572518478643030088 17042625794346059205 9992647677901180651 3901104031176455034 564541907181574754 10446613278170063683 11596522115244926523 6191523734214580172 1134498585387059949 2045897933047741944 7241819474525586535 45499770549369001 17849755740408311456 18254227675972052918 6815235764237647135 9022991427451133657 1645003632015790339 11135226243955564370 10568154734425321347 186459032613252975 9706124164632497246 13108223705292294764 10297433506355415538 9177943375767762539 9573890300899345666 12697445455014237174 12649076265907095211 15439938789786568956 10619125069124039941 9352814686519402827 13553515241379422904 2199500577303438621 6315299712386322626 15247103260301782629 4048866386399994243 10718557808858402200 17445271368399791818 5518951421104603334 5348382614850694889 17528624585730148980 14286255742535193732 7861857056276539417 7587632144549469172 9421036389000633338 10353813614739665240 810427176682735549 9496201596794859283 7969463001040940902 15300755141374300465 9634476053189083886 16402372550492628056 14538797622169403486 768170538463608768 5718354756192938093 8667807814748828091 16492600750136586277 3173282211999212054 11681162286150253784 8178828679469072252 17863897876496905642 10714455589217408734 6219012860354066491 7937983711394710250 3363297024093936968 8386970036684955414 16064772361298012708 6836997944414690236 15806232252562322773 16394009957467164275 12347160444525372115 15607473866361811725 4598690221006692613 10776122159757938100 2421829242532327052 7713286778848834624 5407170025687778973 11534572412158174277 11067204048670536355 24996558616376133 18089908127609693921 8289659140049101064 14856880611164139476 9941489909618002681 14912998943052609613 16240952943735200551 5038843179844092846 16633421558418682282 8950054020585266088 3554128152591278773 1366879988540428425 15355042694042069652 11931930718587114076 14616373208892251857 16969187697876461296 14816910671445214201 6674380402931440352 17957630121355890066 12859346976150316269 14728306603792421378 17347356748790287755 15547858909835108524 18155699619440412741 12245781321467716575 6452045001026683446 9092570031261669061 14411198292554476362 16308904645090352824 14323172266987560882 4145345306778520330 113774593235024995 9076631383979096822 6018132368570708038 17843672908066197855 5228450822416544383 8814950508340452980 5920794062694631016 18223568915845113747 10920075241536222095 1835776571968538142 6310096511498306580 16533663141565411483 15058089887827023997 3309271455950612976 11398896486356640179 12828788558318659651 8056558273092300237 16047091655364157658 15075950311231752416 6414259028459486547 1748700650579222267 10263608870898827631 5630341196611708670 12805796390799622419 564164673242771610 1616674271271422025 4264128827272946087 17839509803734378515 2268791441134650273 1292162934596852075 10707920278257482428 15734569450616958152 17177440248323841925 11631968693341493076 13477522513131964658 617694759198227204 13565320137921093558 13700724403743661305 5122345845331842955 8166160324584611829 11794337046346200084 9685031973373482227 6775354080480583890 13703820600882741635 10699764084654806012 16500951927445142971 2755680616256249387 2044488521438151567 5740178784624164262 4572941916930328458 14923439799184330150 17367521745954947591 9589212289675524245 8330172101101299252 1374969197436184785 14869816037701473959 15373106361121101604 2681003428838682734 5184564232991285601 3258970391968577193 11793903179102334702 3091392601240003852 10033619981539268479 1534240694354601808 639878362273336191 5838119249311872890 923659567444876430 5073895335970735106 399490444008975122 8812419335110857191 3909731850586246001 6243826606023210377 14411274261755332514 5136552417078057588 619341266899369938 8283583249788725280 14336317080891610705 17135168419358625050 7474502725899101683 7099815109620669572 3548265486965303784 15208622554228107885 6868760032079849227 2115316069912511729 4242596548379612725 2252002526010495771 16245299715906604368 3954198938967412064 14518038533241108917 1828936602437019845 16135619434829212113 16622272514916845181 12268437504439046235 3238968629834171561 10565465889530264768 12478000391969771138 382890858844093338 14329475741507907449 15926266247903893797 15715452045477440214 1533181421036994513 1757894212767516681 3803003065221266847 754172305945693823 7917140138373637874 11652132842340858559 9951008012844151804 7545298959787126222 5535076728952221353 11535687794250148624 5583966960356478451 17020988708271764030 19988791720157366 16957170628412810771 2550451378471677524 4277517447492503030 3293626019625449465 4458609737841128357 17917700645630198162 13150731828845624493 6172689915316512244 6570463213071551132 14878068594079841546 4100398987629536383 4643495100177571518 16155245320617158009 15197262901993492537 6988033123966477688 17481573301840152312 3012085873494850804 11160846085592081716 3338025212257029779 5934114418738293484 10582019852908039437 10075611089184926030 8722243326070966824 16478904560407633595 17107934155943001609 9634014299541855894 6295866331594146191 3937059679615250140 5374076909431468917 15474680742017681513 8645927775645985174 13397736208810834007 6393350426701606610 11434977740754838965 14172996759034937309 6755727596132952630 12759933457631027961 11987745150172813235 309936694307852004 7932955798707193857 16427355837850612722 4056232054660239942 16919865802370395291 5105341278152159081 15817485893948001416 17826949287751400188 7791111481170052265 6333048622005646536 17689494769223405639 11116350409868297106 12221715147055798516 8278295368239263509 9127567109850540671 220
next_genome_id: 10000
next_species_id: 147
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [4, 13, 28], [9, 8, 21], [10, 7, 23], [11, 6, 25], [12, 5, 27], [13, 7, 29]]
  splits: [[0, 7, 10], [1, 8, 9], [3, 5, 12], [4, 6, 11], [4, 7, 13]]
genomes:
  - id: 9900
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
  - id: 9901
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6737838468132394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8727181777491779, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6256201795499559, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39615980906051784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4757179332367436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6974521713458466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21848576155267918, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41272046425072806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4889772735094085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39471198278533226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0965404203922906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.562949950532042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.020283582978368908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8661295081619155, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3968786557171984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4112241740081828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.312102374822651, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7545360215620543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8514778126720726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2796551747772033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.14674255892596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9904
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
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
  - id: 9905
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
      - {innovation: 1, source: 1, target: 5, weight: 0.172012842061456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2942479744387787, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020001582303775578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.755269770162251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.108946241444464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9122527901992927, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9005619910652961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27054937831865655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1826123613348406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43015427910487763, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1724939723938368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.2455917492083284, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5160102155045556, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2676156236238634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2861634795678343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1184778408498026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37667542261692466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5045523808732275, enabled: true}
  - id: 9907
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2644845770821892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.008664050289895, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5402478717351666, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.40276041156142456, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9048603948134242, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.71419038272295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.604005374696696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23683059176248045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7280689597948226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21873464274928597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0988100565967587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9477510310951596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8866289118075356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8272830960040127, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2065164212256585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9530310961266348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2208307381089396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37029139462247207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1298371148775206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6737838468132394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5203843477261532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8214688333208993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5451097600649226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30734637073232224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5014043602437976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9055440771334277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1193894315719328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.7359109561564228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13125567842350075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8844342921223101, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5829183426766118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29197037879885757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7627636876013879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5501609951472386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8904854956142313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8103846430620532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4606159086295747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.48169294971647925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.168188247677569, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9911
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
      - {innovation: 1, source: 1, target: 5, weight: 1.2990046627989134, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39851212217029963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0484034948405618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05971685404986071, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3595154599198063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3757951372219457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48873571984670894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7959878680115944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8364111235471723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2242143674905486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1732260275398003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5564012553544718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3697266969786845, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7923914390050313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16705407325719568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17331893388640007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3641978750865645, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2746568639962719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0922496872498395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0762668425048515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1193894315719328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.741876587002541, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38273038877157384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9528948552365976, enabled: true}
  - id: 9913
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0344969509745394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8067584390907108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4533963317995957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7785337715179486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.28687970653515205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.843762062199725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.245700137828323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2421502378235256, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9423638871632671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27601840285925244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5022882750248434, enabled: true}
  - id: 9914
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2313547455040289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7936139341647881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6889980581541622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3109712126543556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.038904035407342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5866453454274358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.7567374871333845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43443019663580523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9915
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6481226912340403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.169575177289754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8336909596264674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.272151278166682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8725265173565864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.235712805806911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17331893388640007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11135208842098498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8515729740233312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5041649826327417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6441594272185731, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0081411965490428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04527186587338883, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9120971744432791, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6659305800444723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08357255385354911, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7806367386170499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8832467881342365, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48555222886987837, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9178046686823915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.719941402672228, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6309100797047353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48792775235492125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7828426488346947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6917781987815076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.557277833263594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8479068259743926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8155159762070245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0969734760721983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.45710684967454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43443019663580523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6026660463033362, enabled: true}
  - id: 9919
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.900096637649517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8688526901147473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.568780198246241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.179620869835558, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7627636876013879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6633705172630013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8904854956142313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3256160889334375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6535000752334131, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1907685959918466, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38469349097849304, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.960779483318564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1676715008617986, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2933015407134401, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9920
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
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.291286957793225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9141008938692736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6518523410762793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5808059474810328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4808502093009282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.45710684967454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3018197954981938, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9921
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
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9758774701662387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3757951372219457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8398562292803189, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03748954276254224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6647150205491631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.39415629674869307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9922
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
      - {innovation: 1, source: 1, target: 5, weight: -0.18811301138836856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47537462645486145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5492543510791046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.852819546493508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6884945743901546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08915980937459464, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9185923797812745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6340590227072865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17331893388640007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0938840069004116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7766039717447565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6365372703513907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4992883346655734, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49794717254953585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.030781072157266665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9924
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
      - {innovation: 3, source: 3, target: 5, weight: -0.24408693551464167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4858345800526087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.25695377973973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03272544451497378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8191443417574273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.263133352879985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5853758021702391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.548031292039861, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1193894315719328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4775428732326161, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3823555271591583, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8172179181694668, enabled: true}
  - id: 9925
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.060802268888088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7943305060806076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7545360215620543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.772288077653656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.507702577094258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23075684386550016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8400919941772311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6733232922896695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5003543321436943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9926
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
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7216269533719519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8508004486176388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5901466189488003, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4656150011390918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6879387868410087, enabled: true}
  - id: 9927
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
      - {innovation: 13, source: 3, target: 7, weight: 2.9487795089239484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.650334583999549, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04605039992458704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4169843640946743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9928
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
      - {innovation: 0, source: 0, target: 5, weight: -0.013993906551659108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4300248374476716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6796591721160263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10614691065976287, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7911112349551799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5987320649851275, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9487795089239484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.144330210691219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1356629602924648, enabled: true}
  - id: 9929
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03489074548463211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9005171084870688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5731969968418261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.356081967676633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9487795089239484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.332303413594558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7067035301578118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5360304251933834, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5465751797120022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1622275970870386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9477510310951596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0823155578879093, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1432203210179506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.185272957093973, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.447041826059694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2142032823768269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7444797712200681, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9931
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5999372487188386, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.028496107289477934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7545360215620543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5930994805417746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3647080841197707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19830349507765066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2931802101167742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.24524968798068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.717632267193228, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13780674389372513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4405173144737568, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22006951456432594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3884268805112998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6917781987815076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9055440771334277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.758359900042899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4404578277166342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.038869510284247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9109460667176041, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6026660463033362, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2449615693904763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936689220832255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4403589433788389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9904350302400595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6955499940991152, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8779708130381931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1357381302017489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6511828191874347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9934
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
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38497959984728813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.014565979465806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10241789930732725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13469938322795583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6307284267628868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2078193790673812, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6307301926430406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.674088972266292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637935379610108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5528932977740304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3595154599198063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6016627622970927, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3474607824313214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6417303928002357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.874512615584498, enabled: true}
  - id: 9936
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
      - {innovation: 0, source: 0, target: 5, weight: -1.0046495745900872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0883541235169612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6433405316224732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7627636876013879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3120243062080486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3719126812461748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3585444492437584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3641178812780859, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.425838073548009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3622112853227082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9549764938573493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7603477731934494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7067035301578118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7783096206852763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5784101701408098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.991360782515301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.425838073548009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2786427802902618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.169481978317759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15123327731898262, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.013682657582362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09511376951559783, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3700689357757447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27054937831865655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6588797403776611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8065489142918547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3153344439251968, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.050906847187272, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37667542261692466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29438113794734, enabled: true}
  - id: 9940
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
      - {innovation: 1, source: 1, target: 5, weight: 0.7590211722696004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6669309014612813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5111715178567402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23446444651814552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8719247503220653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32051636248396226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9096530961249942, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5089046035790945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5558840692972624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6851288011449361, enabled: true}
  - id: 9941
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5389625950985311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22867697075958143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7327087647305507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15653691428609856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20646801757568298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.389361342602893, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0030519092729562047, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9942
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5309536597376665, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9347700538978374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4560787151188642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5606420202728342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.42622200063245125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3515605947110423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8748634067451149, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.269803681589322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5293385289172685, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9943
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
      - {innovation: 0, source: 0, target: 5, weight: -1.6040234281629073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16432498936983841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936689220832255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2092560225477275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5883839733499534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1317596735637565, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6060303444433184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7819433478647488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8413476894101087, enabled: true}
  - id: 9944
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
      - {innovation: 0, source: 0, target: 5, weight: -0.604230651323711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4660025825716686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.871745793348246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8145564127275721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5239452995436005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.888059081447361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5340266724558718, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8362377186714806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2369910430288227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9945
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2690079800844446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4168439639734194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8030674894775034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.397052130920608, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.254530423695293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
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
  - id: 9946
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
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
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
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.912829361022892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8645414243843321, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4975255489253071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7340074998116225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41959210452839013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.610673037575205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.171844093518015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3884268805112998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6917781987815076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9055440771334277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8767655343579657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10107675859917131, enabled: true}
  - id: 9948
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
  - id: 9949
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5215013969192679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9263571240641795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3439249925757997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.568780198246241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11700991123755733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2571818061482123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15806259268525658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1687008437797641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2065164212256585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0019504605869949, enabled: true}
  - id: 9950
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936689220832255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6588797403776611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07962724539094915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6196538429215837, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3807416638607296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10422620487311318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4556551262013539, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171696502629124, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.713802465761597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7440275143128461, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47684045054222346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7674897816050088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49980498252991823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.019136489862573658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9487795089239484, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1393852314691757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6316313533411833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3400919017665496, enabled: true}
  - id: 9953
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
      - {innovation: 9, source: 4, target: 6, weight: -1.3493716133078713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5338907920820437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.096940029355693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2753219342582316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9118949556403333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6568263708449236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7148085768543486, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5583826237375636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2482223012481456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10422001397167188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3595154599198063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28202348301798813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38273038877157384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9955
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
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2711418658008253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4096641381679844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9956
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
      - {innovation: 0, source: 0, target: 5, weight: -0.559804994193766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24647768543388726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17682968196913604, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.890597739779611, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9244980213821392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9490046061538231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6628301479116916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1905339272013611, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47609796619422956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9957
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5117462616681714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5404290148376445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1023293537132295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10422001397167188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9761876931713457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7979682788925211, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.730407037253398, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3983131150983508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2963759514425808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0868378479249192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6218296636569279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38036302507122366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.017840353358449856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2062196509459757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8515729740233312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3327303783608488, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8856756691440121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9366282163838044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9959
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
  - id: 9960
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7042517466948233, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4779007900479582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5109743375893099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5429794506568065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9961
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
      - {innovation: 1, source: 1, target: 5, weight: -0.937824723241159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637935379610108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2059646308981967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4283273873451365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23075684386550016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.88478253056769, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6006014375444577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.639763652229482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7535196019840239, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13238203452246497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9962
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1179980230642774, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6601928437424834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3758665282941538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.433862786666267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23336073682730862, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47636598326358504, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7937723269628385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9963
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8902840505899869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7263197773741292, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6971603432626885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4976340714051406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33696274200429166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9449479620505007, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9964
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48736595618585443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3622112853227082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4605494647852805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8612989118914197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4426135824520834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2263190664252501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13125567842350075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6917980068990134, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8308290327488784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8688526901147473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6198362996607012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8447735945374606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22396445105846485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8460899556720372, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7813903589415451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15803269234856132, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38707361057923984, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7038178269847357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5473644426579952, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9966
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.568780198246241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8145564127275721, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19838915111978167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.692376996456106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.010452139366555757, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2065164212256585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0279030368028612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7820317709154765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3248263758156857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16400150777737932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12899291947715041, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8422583763223497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7136065960349325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9968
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5657109394393347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.213852033488232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9849142490405192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.568780198246241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5207656878211866, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9125414093414905, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8904854956142313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2065164212256585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4413671103401373, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9969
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7496536660665425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20645758992113628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5382960742662827, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6153189659816839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32124979710623464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.540352948276597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3515605947110423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7935417056067702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7324872546303538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8383794424418446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43443019663580523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9970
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05910237890226766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1150964799422864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637935379610108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8872506166491931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10422001397167188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3595154599198063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.12964704251936, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0656835750456533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8496950978536895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43443019663580523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6350977992074105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7303863068549183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9477510310951596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8652153199231973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7494921765814255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37667542261692466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6058040154365592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4182438178382346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7637935379610108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7446351440358959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10422001397167188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0239466025744388, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4155981683284709, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0903175589069813, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.836387488740256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37667542261692466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3085322525571779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5203843477261532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.425838073548009, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3622112853227082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7769565356519926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.954086305731438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7067035301578118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13125567842350075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08884226988998628, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22092995507908408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2765367551194565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07271934272853553, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4212834637880416, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6309253976608108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.896649062239718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.037058485905699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.709372623788274, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9975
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
      - {innovation: 5, source: 0, target: 6, weight: 0.0850938199383805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3919768478894343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5423713782236391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.944964660992095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9941073938653516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.141360064003583, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0177149591127252, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9976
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
      - {innovation: 2, source: 2, target: 5, weight: -0.7249135678956691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4361731451210167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7056408630125253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.024680234588078998, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2812841609002878, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1440962719001896, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07708107999881858, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9840923372070144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.333853686316655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24333525381658638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3374929684163288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8620476744058191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3595154599198063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4519056015442382, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8012169974919577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.745856472612596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24931284675999654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8235496066136002, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9978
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
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0095205335921273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1289558755987694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7645969683957841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5931261476913305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3622112853227082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9458423431560083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7409169108539324, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.881541179678377, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06420766877078, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7067035301578118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13125567842350075, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3419253482834571, enabled: true}
  - id: 9980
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4963193394008687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27054937831865655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9520453741950841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0038792844647282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6917781987815076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.395401304939525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37667542261692466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9981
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
      - {innovation: 0, source: 0, target: 5, weight: -0.37574870902336455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1847660745850206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8863449432185166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7532939915191289, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5756136401667082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1554791833596123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20173275242346467, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3512109500039475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0803218244903707, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06884773073408346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1955738106611888, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9154657895462626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5310695821487714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8249705041843545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34296243099543977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8796941808557694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4260641260385363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7570938039977043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.828406758274042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6348073870767323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6710189539063841, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1466987529215404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7081611950166151, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9329898929969667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.494091953643674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.45710684967454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5239146093166296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43443019663580523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9983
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
      - {innovation: 4, source: 4, target: 5, weight: -1.1414787114072766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9421301963188489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2989706329496004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7205812854701168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.798850365708419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2630711916239915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.906748867692792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9797135329611417, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4606159086295747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5252024550270221, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0928037939621744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5509618268607792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2578455108349961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9895944253835903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3295731330648488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8967197934348905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7936689220832255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.210791020776659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17448529737926954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3758439220547498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06437536299064395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8070660806058683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.412162049676183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.005162306937513739, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.528322589396694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0306594910610827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5958882509907859, enabled: true}
  - id: 9985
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1257070524109374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25559390009111665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012745161898449958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5714518015845155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3644665733003514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5641126128201407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9064488318208631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07718204333218348, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2065164212256585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5160635369443725, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.608325074769757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9276866614970932, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.489411450470409, enabled: true}
  - id: 9986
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
      - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2377129532266013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6435065849238308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.911641809564635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4810134876709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1667801809307141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.933377384231389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0675245461106122, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2079841387948274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3547962104650377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4232273856844775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0754846034349126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.4837442532872025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3583865602094072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38273038877157384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6168302436695332, enabled: true}
  - id: 9987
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
      - {innovation: 3, source: 3, target: 5, weight: 0.20433338641128998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.47423730029442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30086150968172576, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13918407162685287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3763278351255055, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3460727174089087, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.66200422752508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2948903552505209, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5557102141489856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5163952795977549, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6208463624101531, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.031245482092491, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42183466084833665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.060785363512750795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6679508583359017, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04931065622060393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8585466774042796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928823536206892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8757443946844693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6910091666527964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3994271236966909, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4644164066990515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4448565103096946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.094167088049668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0499944918369595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27630269747054126, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.007773254416285633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8585466774042796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928823536206892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8757443946844693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6910091666527964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7471105060529343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4845224604892195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.190036543470026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.9829674114069207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6485705034233442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5914400745455237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4991354710523503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.336335821554077, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.510405029995787, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6472165217923305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.007773254416285633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8585466774042796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.720625253703636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6049292987801838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6506422022808311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179117725354664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6747754445497779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6609471397628077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4845224604892195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8444953093849623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.094167088049668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.044332359174016, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.448799985674326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11330125404445825, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8745999669886906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.612197323144836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4602141839401863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928823536206892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.874273221097771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16881342539954058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6910091666527964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3123761100742604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6747754445497779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4029878568500669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8444953093849623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.8017771029556404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6537474299567485, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.041954896258646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8667003560546668, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.007773254416285633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7179109585274384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928823536206892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8757443946844693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.534842452066369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6747754445497779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4845224604892195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8444953093849623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.094167088049668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5101405748498484, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.448799985674326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11330125404445825, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16277828057590035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8585466774042796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08754816287974188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5327053048821861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6910091666527964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8958611995364627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6747754445497779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1492319027526223, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8444953093849623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7762789198917477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.406317314033042, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.448799985674326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5254472238626733, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9348983350186958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.007773254416285633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8585466774042796, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5300161385564799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5928823536206892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8757443946844693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9110764949286829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6910091666527964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8003468769325299, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6747754445497779, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5083534967542176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4845224604892195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8444953093849623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.094167088049668, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.448799985674326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7534787797032358, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4820530852375515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004282243338134317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8452979564109665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2754624994207227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4620066590693497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44360172418560545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4020861963374682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.99997788100591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6805080726331847, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23594455289731942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18215129830451707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5351234068381057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.665801202038266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5269217360817315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7185788247700846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.923421136367157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27570924297334437, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4820530852375515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5115124915132206, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5476378195565221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8237369789383615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4574362119474427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44360172418560545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8395503342212334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2742231640811377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3435310483842947, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23594455289731942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18215129830451707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6848675624402492, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9540233712971292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5711094548820328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5269217360817315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2267929239716873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7185788247700846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.215897402336591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27570924297334437, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4820530852375515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03843506663761434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5476378195565221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2981173723191652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4574362119474427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2721522471082267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8595651203352276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.027275858960912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2970548007619604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09960505022792909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5676082282546315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18215129830451707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5351234068381057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.665801202038266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8751568761311868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5269217360817315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2055215824355123, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7185788247700846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.629554545780405, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27570924297334437, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4820530852375515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004282243338134317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.988452552117617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2981173723191652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2759423387818811, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44360172418560545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6058956269795917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4020861963374682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2970548007619604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.099889354120935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23594455289731942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18215129830451707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5351234068381057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.665801202038266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.290278300676845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3026251280916894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5814270000317223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7651926449301474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.006031815508711902, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4820530852375515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.004282243338134317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11514202182534339, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2981173723191652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4574362119474427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44360172418560545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.353879229531778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4020861963374682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2970548007619604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09960505022792909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23594455289731942, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18215129830451707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5446478126172605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.665801202038266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3108356325070567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.058952067123682894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7185788247700846, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.923421136367157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27570924297334437, enabled: true}
species:
  - id: 28
    best_fitness: 10
    last_improved: 24
    created: 23
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987]
    representative:
      id: 9822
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
        - {innovation: 0, source: 0, target: 5, weight: -0.7664276995644583, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7126662783979323, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6179205739130242, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.18287610454883968, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.241226977203882, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8145564127275721, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.11523973139165737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.1482695345206269, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.062259528753078, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3830629911134039, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.776723571533314, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3444523830479256, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2647997858351754, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.713973398673445, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0817070000390294, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9286479682930089, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.0268594198061165, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0081411965490428, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2234843696963083, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2744744370930291, enabled: true}
  - id: 95
    best_fitness: 10
    last_improved: 80
    created: 66
    members: [9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9881
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.624900031941599, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.38225646956781145, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9921904416130374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2981173723191652, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8619217282788147, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.18848440685424184, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.37459338098539513, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8877989840544513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0507450022231237, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.09960505022792909, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.23594455289731942, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6134435147634119, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.006686935076199, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.665801202038266, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.8767815066083593, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8501915952714358, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.06623610391734, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8002903758858988, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.448799985674326, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.14201144504702, enabled: true}
  - id: 145
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9959]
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
    members: [9978]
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
# checksum fnv1a64 6eaa9443cdd742ed
