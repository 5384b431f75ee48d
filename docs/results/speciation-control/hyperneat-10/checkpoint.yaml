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

rng: 10859792959004654706 17623369101802591354 9279247591438726870 2242982881388690199 1412652483921246905 3081047647500891724 17698956524635085994 8251723035122603399 15436585906551461346 4810386902970122025 7176541625262310342 7073780808390109297 7936070785204892608 13195063652798531013 2769427057693281294 14460055541178530606 9687775772447059328 18429011195431859478 11049837237028577668 11131648827621927122 2488290411138854342 15589109947033160558 14964524849748175318 3609812870975509043 14049789764171485675 6579291199992971541 3737202166132957161 11353102789228759061 17972541780838705402 15927147423674990887 12140210206083927868 13653545999693939005 2797432957301251568 10376152310395676198 12050834522874012050 14122014803676188383 12363348669634638157 9782311552619161112 15175808713655385217 15842409561871668394 6001914636354151441 11205042584233786845 18066832352873197028 16979889653350514525 4927549136863502289 519877608713903390 5750693498311604552 8691806458756284835 1155323301283520406 11956015518313418190 15713465947406176286 12827830778999817952 7068772296282871184 16139996667102827493 8366436301979499209 13736806052784142804 3723913418046678263 16430144718381176141 9364844244555918941 1391928533466998941 6839163885490033134 18070392720311772983 11073812770365382178 2978913452387449171 3357127713213655008 14503763063301003759 15454940272351371012 7161576355654034921 16199344416963873011 3736219663989260749 2490065001133859218 1448645376342802038 11134481923496776992 9341793952493214498 3962688568746078602 511486718641016695 9139879953454556911 14720269805893553783 6490808362041883065 17380031531416530930 4594648251382406167 10826906724115423410 641063739799773393 11319698028682973997 14626129638933032148 3743394763998583971 17734403360514849640 11544708292152120275 9234555743825917854 13171898147075566500 14207227921898671853 10035965406986702308 3571212249958891024 11487706154313670853 1550034851753856040 4930346764574431917 3700108972767777439 17958596412536386050 16602692065069629745 8857718613993984420 17938290641951747875 3435098005851692738 1726149225949426679 13098103383104653244 15440372528595761465 1975030261318902329 12318988051154606512 11024852402051864174 1679616966462968732 7787703515337207285 11369244916119485169 2555554853254361501 3213003344070692201 2116450414807294472 17437131928401666194 9891377665307300941 8211286433830336025 6621407298977782803 9121069688177638089 1981608227476810780 5848730700370964756 15089926157451748812 5443811638631984465 16245568723342918988 10407651483502804013 3239541724206454902 14365117497151156321 9224396671390741073 4294109370855543386 7312413866283048075 11099393910923347154 10484809520750039599 7924753183468105681 2826736971870540926 7326152914082614215 3124375847088962311 8452373889277679843 11120949416858209528 16976257737236323350 8451536395967431795 5902159799030964996 10617168355786839111 14992197173571909503 9488965280020377703 127507732802294045 1690807775555240728 13355698527078597520 10944482799710963926 11262282111100166874 4578197759073338673 10414451226855609680 16035170331762010372 2097504318636355258 10828480104569856418 4263981270398368708 5679714139197244518 9197354315500099460 10231199985629831141 7237224824354422733 6613088885134494244 12647777284226088748 7204542010154140989 18154382320794956701 6710581594738232904 3789490806840345112 2905952227335774577 7211931447002839605 16840549793729207275 14417868629310002084 12631840947640851222 5691985310162032165 1844960437756008375 6329223839771304828 12818898112367902322 1634317220441372065 2440556327119826137 7117699535732357244 6656190975551700102 13775846145279531262 7653152428068791914 13494016711645836423 7642076627860919833 18319224689887592290 16958939169438070772 5129075388754415559 1033526658811450225 13000057033984579988 14861190363503584470 8775868913671072958 9354454120030919756 15786494095240540954 16991806043472813122 15900721639665261267 8732901339806802264 10624064275940202015 12954131068238396561 3081915368627162132 1899213938118124838 15785466271524847915 3300000632716089837 14473881987552918559 3768694985761163478 16012942071362052112 5928874948586802278 359971027498250298 2681973918320937309 14528994863259665920 210431749537074048 8690201268702462859 11782459521810166617 5425938740552795784 16804449099646653152 14961399873619338240 5138780904691286702 10982028662937055652 9259880815420914954 8703982403937189806 9389207181554320608 18368572570871794207 2353848470810311908 18342634964890663320 11734860000848430397 6400002736736357124 8698273600237075495 17799747428967068787 10261693668746901829 7515307432456733636 5860035275391031303 17533627531998307443 15481483275911987824 9959600120570404298 5255879296859691291 17650669738592673832 1354436450687696973 11177461712787702409 9117798650808843415 11741611039780135160 8652001930633852047 5750848954412668981 14739779302445448849 12288691389267446062 14718539334986684445 15264276972077632002 15206011479875880014 8577696247638742079 12900476908991946019 1599587693191990247 9556395328886198109 8790378634768526039 52533240267647817 3144704059192134243 6726183000352895707 13425519393947712405 5156994426882830274 4797847344964587531 4395639516305491080 136303620279374250 81545166559250050 9716071665658465036 2322794774254065131 13584818857497321886 14679434780005201376 1379737863554416343 4179409741522591508 17805892177024483605 8579795436513432870 1663134126614405879 10698230823458295573 3382265336642878009 10012063776184406430 7125686671721329511 6501119662692750291 1596594934480879478 2466542611312984754 1283640624095652927 7473443880237780857 15943791923640288728 17927931601513811175 3042763108412623648 3456749561563825603 15755154862100558811 7965656853181430552 1744222067453048166 17921112545469817662 13821439720486605564 16095187998418161619 6353829764800709216 15374471214283560049 10816701282911384187 4972525409334906148 12679474265963128116 2528014984319605237 16414493890532106340 6753658902948528669 17072596859426454326 9440556891480858941 12746945284454460167 14832841589684137589 3914813883620559065 12380922825933837519 5257685126888995308 17054325549827296575 16520080739901877335 16760257394435798099 15659650656592720132 14950833971812356779 15046388236340501592 5965555005904280430 721974634556339084 2775656799115176540 11695929233011698946 4323194726359292511 237
next_genome_id: 10100
next_species_id: 89
threshold: 4.800000000000001
innovations:
  next_node: 15
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [1, 13, 22], [2, 5, 2], [2, 6, 7], [2, 12, 20], [2, 14, 24], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 11, 18], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19], [12, 5, 21], [13, 6, 23], [14, 6, 25]]
  splits: [[0, 6, 9], [1, 5, 10], [1, 6, 13], [2, 5, 12], [2, 6, 14], [3, 5, 7], [4, 5, 11], [4, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9938313905891839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.342034259189821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.288377152833521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.127101966742117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.349555685834157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1174933209951887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1903325406846152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9938313905891839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2675401825478865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1174933209951887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04319171387975906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2677431181906393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977912381496164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.498905200560058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.416343825773205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5813934710687124, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04581871090611006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3156682762772805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4286411430793011, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.498905200560058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1794848464433347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.005462451442272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04172268474268159, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067386170740717, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44524363280640455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16370818601675907, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1794848464433347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3418908916538254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.421049285983756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7706742828427992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9160730070121876, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690188185330549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1047186371632605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3672857691225526, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.203919929933594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977912381496164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.498905200560058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.416343825773205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8414291992551757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.262519114855893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1903325406846152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0695315505383778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8370482519054551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07152104138733245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.412207460605725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.887103276270502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9015641732899575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.173962363375906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4620930896268232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07152104138733245, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.568385988661221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.015431093343732, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.476730859139633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04319171387975906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7818033025304538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690188185330549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5942189291053223, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.527481053568001, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.172282350773129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.763793681652723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.309746260777354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2075940991074554, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24595246104541713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.07817210697619234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1794848464433347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5630482606344758, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.908409575201559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977912381496164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9013749295830473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.416343825773205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0142351360342694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.476730859139633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067386170740717, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14762238606136377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3156682762772805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0196529720343805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0415706983523125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.861335410680031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4216694947816255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5194081523956475, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4051441387397308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.8960369189174235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1047186371632605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6401491626024524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04319171387975906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3156682762772805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977912381496164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.598971922449115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7118027334519355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0142351360342694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9000968570343761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067386170740717, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6976933917872192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.690188185330549, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3551788190797023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1047186371632605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5770299301437252, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8959569258328475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.342034259189821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4711303319806164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3193037095351522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1174933209951887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1903325406846152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07038951431033857, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9938313905891839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.342034259189821, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.288377152833521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8133383702111545, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.349555685834157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1174933209951887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1903325406846152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8215661663800095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6163774843461236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.709719226241384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195141178781177, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2677431181906393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8296674653729585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.498905200560058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.904364753854531, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0142351360342694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.476730859139633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2075940991074554, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8036628950118851, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30302378608896513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.435383553265734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7049060471553807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.842329059878671, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.621911662112522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2075940991074554, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3977912381496164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 6.4192399093828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.416343825773205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0142351360342694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.058932012373756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.173962363375906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067386170740717, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599144623495724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6438825547071232, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.288377152833521, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.652384576326918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.0304637658936455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2355373572547856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3581900492637312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2075940991074554, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9732481877598429, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8952858554422516, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943824893449848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3911594208103777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.416343825773205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0142351360342694, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.476730859139633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6981795988159797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.067386170740717, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8865393688387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1373547323231696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6013632896809338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3897758983340602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.815934443642619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6669824144822196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08883621460862479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5694408222068503, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3314033683937123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2566214597040742, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14328522989587233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24266241709893083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4034170755631279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.605887693219008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4119138194093113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7756199532186288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.504446758531756, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.299013319822711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5228475590630642, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19504696302451074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07207863231276648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7948500954102756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4098411155969632, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6244819475517589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24266241709893083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7608065480944322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7388226482246445, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2559666513380134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7260984801027877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7756199532186288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9694456814696277, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3020019684029416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6780061275512685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6703460586978573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5999489731966134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2857672708193597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5402741248411336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.101208127735555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1226372430324036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0914247739341425, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4598645427569323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16091078998430342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19504696302451074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2061695166648216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5402741248411336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5953391831508837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7990226272619707, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6975227546471423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5488341066034779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2553902017590683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3140217458941956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1111366041394706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7990226272619707, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6975227546471423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6013632896809338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.077873905117439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3140217458941956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8891476346339908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5953391831508837, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02267005306970582, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8865393688387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9570089410380076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6135878131090425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.286568950439069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.294871334577214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6477093814733124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.186714119781876, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8865393688387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1373547323231696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6703460586978573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5999489731966134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3897758983340602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7397358743354836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6669824144822196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08883621460862479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0914247739341425, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7716465156199874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3944562739742032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0861512649562794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01713613688579388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8409644808065756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3140217458941956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7756199532186288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107885413336212, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.222315488246212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6780061275512685, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14328522989587233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5999489731966134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1618498273324319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3552563860443763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7348805090048895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.186714119781876, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4598645427569323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48625871633589735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18770177327992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5999489731966134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2857672708193597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.815934443642619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5402741248411336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6669824144822196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9960221543902374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.186714119781876, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.753231114644847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3121718722223203, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8984691067383366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3897758983340602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.815934443642619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.289769250687805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08883621460862479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6565468520064681, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.543136936233061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8785369187982892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19504696302451074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2857672708193597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2505675179762037, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2592331592388768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3382137034614611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.186714119781876, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6597425615502952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9570089410380076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6703460586978573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06772668297165552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2857672708193597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43216377660130334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.004344772232902, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7348805090048895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0914247739341425, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5173425730006644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0067201904478957, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15648452144526817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8216184288752879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8979376512333888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5402741248411336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1098769281684873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7348805090048895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.527198203921213, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6820395239610315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6202593105734955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24266241709893083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8545840366766437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2559666513380134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7756199532186288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2177783420539104, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7081013396080975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1373547323231696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8716773176173098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2857672708193597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6669824144822196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08883621460862479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5694408222068503, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6820395239610315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19404369939535188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3140217458941956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7795957271155961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5107885413336212, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781693361709499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14328522989587233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19504696302451074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.397369287744506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5402741248411336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7795957271155961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.186714119781876, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36269965314198493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.569486437391372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41264772041677955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36269965314198493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.569486437391372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8284583405453847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5245068460724709, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5565550818799849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7446512995372276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3502414556320682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6998953798666363, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4861378208187049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4756509598723522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14903446623014271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06250371162861512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.563737241944757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4818776135831306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3716021338619332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41264772041677955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2367035888489395, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04319171387975906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5992860063554786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8539265800321151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8337264104033422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11660017624810648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06250371162861512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7669026022636154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5565550818799849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5992860063554786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9954196041897644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4756509598723522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014588585736418413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3382119118582636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.056823500664501, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16030954964661964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5807093659836204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36269965314198493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.649776000788613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24963891730110843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014588585736418413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8483753350599544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.089827849285551, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5197801767374604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5565550818799849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7482621897704074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3502414556320682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1632996935060111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.051527268096561524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7734945238178457, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49073684641354287, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2733533899470516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4818776135831306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25910086190713594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6134686323391128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6737605972682639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5565550818799849, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4412105180479312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8381481082472506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.635520372302226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4861378208187049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4436360923271532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11660017624810648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5482814815511521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1924325842788717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5745390253401848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25910086190713594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8700387541715223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5611297992490283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04319171387975906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5439224377182617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.179618137693433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7957588674936777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.768308015466969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5381589299843642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8426366009803559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4000163384257376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04572683558638768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37258191623005765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41264772041677955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9247838666429111, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.008233772342693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.33524506518588637, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4000163384257376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1763888206526055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5596330371304081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014588585736418413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2948144556144678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9247838666429111, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.635160615354036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9182586154709881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.720577527393749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9724607751626742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.293393059279111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12875766741385697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8655641341304392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2721766016841012, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17204092571845953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5992860063554786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5999489731966134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.331619080425281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5846095901293011, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49865646169517236, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9517881497807852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.01051518942045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.801094615422889, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.355807480250394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10206079882656388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5196010162882017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28298838469391946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9318871445483006, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10290758491383345, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.329695907167787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0640222162842143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4861273990360997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2366559958722232, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6184207046370542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9649857169852795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.998273204869355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7880313057252912, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03440870083483005, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06867373743192207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.727440859450693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15150016488375606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7409881843859727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43814628175474635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6823651347877814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6687621947788076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2490235732756425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2287063199073995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4735093050468926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22522650188638282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3968199769956304, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449989697489919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1673913607639643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2365905902905836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.110529209720884, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.185661467225793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.32771719629895846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28727094342099374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2716178025633098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6690347483390777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1316271867287463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3868777682157065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9229685998590024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3016427999531599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2276649079689474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6870131452094905, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24790333368796497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1224626450087936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.033477860775112944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4861312092445897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.03391179015378, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8258208968541587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.779907514151375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1661000918968991, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3108831243142007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07469730492022897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9030794003656109, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3314979421157265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1487495458377734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4856425388353647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5188338562466899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.30712888757430146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2800756462045313, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9678325292432626, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7841395124463078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5287567352804425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3388372563411908, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.091231213216241, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2771035583825074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4450828393296474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4147220489101575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.105032035247974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.94357363355497, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.686644085590618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.060229525992421, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6235112315630025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5710671431817625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.409243720918172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6812059454119623, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43818593487052615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.521915708736249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6431809961342374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2653441090790066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44080548646379913, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31340920648621184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3657112497603854, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.537947087916536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8784777702952551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2886354578415295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24629225968932172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9504396056423625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.737478961804097, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6534206870713523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.618438377824786, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2132888325033635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4459952440043324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32311967362953997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07267174330728976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2997446548070083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1707085711528169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06452969342667048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6378570130366277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.068644454948914, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1223944710262566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0500419669445846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7177819544098967, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2534093986516031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8713377451045081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10883586413687962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04045714615420981, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.008496073944293137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.027218170174545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.663305116566618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8632527116505085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3025702477563872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.836139205023872, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.847764477858357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6271610021115976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3035020184867419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8449768341193407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8035805553378964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08504908611745732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.868011889343376, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10002, 10003, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10047]
    representative:
      id: 9914
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3918862251956454, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9938313905891839, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8683949334980553, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.308075454048475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.207090600744653, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.127101966742117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.0289114120973633, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.7005075590723542, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7858260220368612, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 74
    best_fitness: 10
    last_improved: 96
    created: 85
    members: [10027, 10028, 10029, 10030, 10031, 10032, 10035, 10036, 10039, 10040, 10042, 10044, 10045, 10063, 10087, 10097]
    representative:
      id: 9979
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.6975227546471423, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5945851651669654, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7192108901050454, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.19504696302451074, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3660117322318919, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5599710028790125, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3140217458941956, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.535501585127781, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5953391831508837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7990226272619707, enabled: true}
  - id: 82
    best_fitness: 10
    last_improved: 99
    created: 92
    members: [10013, 10046, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10098, 10099]
    representative:
      id: 9962
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8501141745182388, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.20905465695727854, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2557748658237249, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.04572683558638768, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.145717163990408, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.640413594688329, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4202028583575177, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11660017624810648, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1883253435024366, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6812155695715005, enabled: true}
  - id: 87
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10004, 10026, 10037, 10041, 10043]
    representative:
      id: 10004
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.44524363280640455, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7434199692345462, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.45100720443398257, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0022069103254876, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16370818601675907, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1794848464433347, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3418908916538254, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.421049285983756, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9325970330645461, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4699724463400394, enabled: true}
  - id: 88
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10025, 10033, 10034, 10038]
    representative:
      id: 10025
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8865393688387, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1373547323231696, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6013632896809338, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.592900254961374, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3897758983340602, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.815934443642619, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7159526248603758, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6669824144822196, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.08883621460862479, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5694408222068503, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 387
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5738643730450526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48261088555400156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7849141912145041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1750745727543976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.083738429665884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2075730418601549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6367293855973416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1275425936612231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9692393327004876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.418073582395841, enabled: true}
history:
  - [0, 3.1840072001055435, 0.05752660440282529, 0.34786705575813764, 0, 45, 1, 5.7, 10, 0]
  - [1, 6.647480618999126, 0.2677830917958379, 1.0713938699307177, 0, 110, 1, 5.4, 10, 0]
  - [2, 6.647480618999126, 0.39134948876762665, 1.1503284611328606, 0, 200, 1, 5.1000000000000005, 10, 0]
  - [3, 10, 1.065996675866266, 2.0815229319360844, 0, 387, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.5625787921854113, 2.3866964992941644, 0, 400, 2, 4.500000000000001, 10, 0]
  - [5, 10, 2.150987010179604, 2.8727682650605826, 0, 500, 2, 4.200000000000001, 10, 0]
  - [6, 10, 1.7669977276696383, 2.558212407070681, 0, 600, 3, 3.9000000000000012, 10, 0]
  - [7, 10, 1.8640401054824534, 2.9079585563755224, 0, 720, 3, 3.6000000000000014, 10.02, 0.02]
  - [8, 10, 1.8835229768199053, 2.76521588849788, 0, 800, 4, 3.3000000000000016, 10, 0]
  - [9, 10, 2.143070983495178, 2.9441713224644226, 0, 900, 4, 3.0000000000000018, 10, 0]
  - [10, 10, 2.608397007505546, 2.9705771549785407, 0, 1000, 4, 2.700000000000002, 10, 0]
  - [11, 10, 2.5029325667029134, 2.921373315035404, 0, 1127, 8, 3.0000000000000018, 10.01, 0.01]
  - [12, 10, 2.207443567703528, 2.9141559428484216, 0, 1200, 5, 3.0000000000000018, 10, 0]
  - [13, 10, 2.5196760011068515, 2.849996078500131, 0, 1300, 8, 3.3000000000000016, 10, 0]
  - [14, 10, 2.3451525832294142, 2.646580239149318, 0, 1400, 7, 3.6000000000000014, 10, 0]
  - [15, 10, 2.821111462979255, 2.9565513099425793, 0, 1500, 5, 3.6000000000000014, 10, 0]
  - [16, 10, 2.2179773575963755, 2.7723695521409213, 0, 1600, 5, 3.6000000000000014, 10, 0]
  - [17, 10, 2.509090824700679, 3.089921680146259, 0, 1700, 6, 3.9000000000000012, 10.01, 0.01]
  - [18, 10, 2.4056009603046022, 2.8291852388985985, 0, 1800, 6, 4.200000000000001, 10, 0]
  - [19, 10, 2.6878488281399244, 2.861177497545884, 0, 1900, 6, 4.500000000000001, 10, 0]
  - [20, 10, 1.8158654836142847, 2.697474672096297, 0, 2000, 3, 4.200000000000001, 10, 0]
  - [21, 10, 2.443211354505021, 2.6594870771302865, 0, 2100, 6, 4.500000000000001, 10, 0]
  - [22, 10, 2.443704580235257, 3.4052347924123807, 0, 2200, 5, 4.500000000000001, 10, 0]
  - [23, 10, 2.7079229859540197, 3.5178682921141684, 0, 2300, 6, 4.800000000000001, 10, 0]
  - [24, 10, 2.4290385409716837, 3.177924381474725, 0, 2400, 5, 4.800000000000001, 10, 0]
  - [25, 10, 2.539221442590558, 3.311842503663359, 0, 2500, 5, 4.800000000000001, 10, 0]
  - [26, 10, 2.86554350976267, 3.060017417394277, 0, 2600, 6, 5.1000000000000005, 10, 0]
  - [27, 10, 2.1240773390965053, 2.66070533466043, 0, 2700, 6, 5.4, 10, 0]
  - [28, 10, 2.182331119084333, 2.8423026965951257, 0, 2800, 5, 5.4, 10, 0]
  - [29, 10, 2.3140875378652517, 2.370480427242996, 0, 2900, 6, 5.7, 10, 0]
  - [30, 10, 3.5796039327575113, 3.5107449199482352, 0, 3000, 4, 5.4, 10, 0]
  - [31, 10, 2.6489519477193237, 3.2143459983498746, 0, 3100, 3, 5.1000000000000005, 10, 0]
  - [32, 10, 2.721077599668484, 3.196971258925285, 0, 3200, 3, 4.800000000000001, 10, 0]
  - [33, 10, 3.073133417591383, 3.0926588619735096, 0, 3300, 3, 4.500000000000001, 10, 0]
  - [34, 10, 2.2867643208062387, 2.6066649848669963, 0, 3400, 3, 4.200000000000001, 10, 0]
  - [35, 10, 2.616054461660609, 2.88677752385756, 0, 3500, 2, 3.9000000000000012, 10, 0]
  - [36, 10, 2.169993286315483, 2.56937641432929, 0, 3600, 3, 3.6000000000000014, 10, 0]
  - [37, 10, 2.173326895220264, 2.426842360070036, 0, 3700, 2, 3.3000000000000016, 10, 0]
  - [38, 10, 2.5592368572180617, 2.7545592653785103, 0, 3800, 6, 3.6000000000000014, 10, 0]
  - [39, 10, 2.836760729151434, 3.0629738857184865, 0, 3900, 6, 3.9000000000000012, 10, 0]
  - [40, 10, 2.562812768628847, 2.8528821264210484, 0, 4000, 4, 3.6000000000000014, 10, 0]
  - [41, 10, 2.515847340932579, 2.607152599641927, 0, 4100, 5, 3.6000000000000014, 10, 0]
  - [42, 10, 2.4515840689524016, 2.8652794710230256, 0, 4200, 5, 3.6000000000000014, 10, 0]
  - [43, 10, 3.140032553492055, 3.4303585291575858, 0, 4300, 7, 3.9000000000000012, 10, 0]
  - [44, 10, 2.7403949730496864, 3.0748105410285436, 0, 4400, 5, 3.9000000000000012, 10, 0]
  - [45, 10, 3.408850064608344, 3.370646375373319, 0, 4500, 4, 3.6000000000000014, 10.01, 0.01]
  - [46, 10, 3.3073762916861176, 3.755858710300195, 0, 4600, 5, 3.6000000000000014, 10, 0]
  - [47, 10, 2.4199284793509275, 3.241767358916144, 0, 4700, 5, 3.6000000000000014, 10, 0]
  - [48, 10, 3.078108356962689, 3.278611608286557, 0, 4800, 6, 3.9000000000000012, 10, 0]
  - [49, 10, 2.6941465544783796, 3.3335426803819725, 0, 4900, 5, 3.9000000000000012, 10.01, 0.01]
  - [50, 10, 2.310294187991396, 3.2533602210962558, 0, 5000, 5, 3.9000000000000012, 10.01, 0.03]
  - [51, 10, 3.1326455293316706, 3.7044038169918725, 0, 5100, 5, 3.9000000000000012, 9.79, 0]
  - [52, 10, 2.950037627980828, 3.3029885121350766, 0, 5200, 7, 4.200000000000001, 9.8, 0]
  - [53, 10, 3.3464039815146056, 3.4984260148581865, 0, 5300, 7, 4.500000000000001, 9.95, 0]
  - [54, 10, 3.525647021472541, 3.728779443248554, 0, 5400, 8, 4.800000000000001, 9.98, 0]
  - [55, 10, 3.3364790516832064, 3.54626375406156, 0, 5500, 8, 5.1000000000000005, 10, 0]
  - [56, 10, 2.4944762063121666, 3.11409015621292, 0, 5600, 6, 5.4, 10, 0]
  - [57, 10, 2.900501345487955, 3.1017108918596303, 0, 5700, 5, 5.4, 10, 0]
  - [58, 10, 2.5104294499233326, 2.7119374952359805, 0, 5800, 3, 5.1000000000000005, 10, 0]
  - [59, 10, 2.2682375105873387, 2.594622841325587, 0, 5900, 2, 4.800000000000001, 10, 0]
  - [60, 10, 1.6016501381745425, 2.2360513585214474, 0, 6000, 4, 4.500000000000001, 10, 0]
  - [61, 10, 1.855841349653479, 1.8313883944791953, 0, 6100, 5, 4.500000000000001, 10, 0]
  - [62, 10, 2.586146602469604, 3.6761723482396746, 0, 6224, 2, 4.200000000000001, 10.01, 0.01]
  - [63, 10, 1.9471681241888374, 3.26259847808763, 0, 6300, 2, 3.9000000000000012, 10, 0]
  - [64, 10, 2.3605015821491957, 3.439619455026657, 0, 6400, 2, 3.6000000000000014, 10, 0]
  - [65, 10, 2.1606154575950076, 2.870062573428096, 0, 6500, 2, 3.3000000000000016, 10, 0]
  - [66, 10, 2.18564614030069, 2.8283447586341968, 0, 6600, 2, 3.0000000000000018, 10, 0]
  - [67, 10, 2.6317796930089203, 3.266464626496498, 0, 6700, 7, 3.3000000000000016, 10, 0]
  - [68, 10, 2.0726692170046705, 2.7629117711257436, 0, 6800, 6, 3.6000000000000014, 10.01, 0.01]
  - [69, 10, 2.717610425303688, 2.6740295087118047, 0, 6900, 7, 3.9000000000000012, 10.04, 0.05]
  - [70, 10, 2.5411390843533095, 2.574660417287764, 0, 7000, 5, 3.9000000000000012, 9.99, 0]
  - [71, 10, 2.436888529180058, 2.630321947551733, 0, 7100, 6, 4.200000000000001, 10, 0]
  - [72, 10, 2.5685643228806123, 2.7032424124215475, 0, 7200, 4, 3.9000000000000012, 10, 0]
  - [73, 10, 2.9507367861404266, 2.997234851291104, 0, 7300, 5, 3.9000000000000012, 10, 0]
  - [74, 10, 2.7774390463255596, 2.835663796282917, 0, 7400, 7, 4.200000000000001, 10, 0]
  - [75, 10, 2.567352372853901, 3.093862878025509, 0, 7500, 5, 4.200000000000001, 10, 0]
  - [76, 10, 2.8866959975211497, 3.177162594779822, 0, 7600, 6, 4.500000000000001, 10, 0]
  - [77, 10, 3.018466864948546, 3.075167978302259, 0, 7700, 6, 4.800000000000001, 10, 0]
  - [78, 10, 3.11535926926746, 3.446743249642954, 0, 7800, 6, 5.1000000000000005, 10, 0]
  - [79, 10, 2.0375545126661168, 2.7287838838988607, 0, 7900, 6, 5.4, 10, 0]
  - [80, 10, 2.8215780457975637, 3.163424992565137, 0, 8000, 5, 5.4, 10, 0]
  - [81, 10, 2.6208776129839064, 3.1299623918853077, 0, 8100, 4, 5.1000000000000005, 10, 0]
  - [82, 10, 2.9675648591008974, 3.40039073150919, 0, 8200, 4, 4.800000000000001, 10, 0]
  - [83, 10, 2.413377084105532, 3.2244187416407977, 0, 8300, 5, 4.800000000000001, 10, 0]
  - [84, 10, 2.29615519393497, 2.868974741238196, 0, 8400, 4, 4.500000000000001, 10, 0]
  - [85, 10, 2.4217207226502624, 2.641393328705565, 0, 8500, 4, 4.200000000000001, 10, 0]
  - [86, 10, 2.2367485496845836, 2.3196645941882768, 0, 8600, 5, 4.200000000000001, 10, 0]
  - [87, 10, 2.0477534635131347, 2.3918347294976656, 0, 8700, 4, 3.9000000000000012, 10, 0]
  - [88, 10, 2.793021128894592, 2.6380164610483976, 0, 8800, 4, 3.6000000000000014, 10, 0]
  - [89, 10, 2.523918139579546, 2.8422827549801557, 0, 8900, 8, 3.9000000000000012, 10, 0]
  - [90, 10, 2.8348083022995043, 2.9949425340636164, 0, 9000, 7, 4.200000000000001, 10, 0]
  - [91, 10, 2.383249116087891, 2.8471280718431227, 0, 9100, 6, 4.500000000000001, 10, 0]
  - [92, 10, 2.255754062296751, 2.577355221179303, 0, 9200, 8, 4.800000000000001, 10, 0]
  - [93, 10, 2.802972046795933, 2.8025635949522583, 0, 9300, 7, 5.1000000000000005, 10.01, 0.01]
  - [94, 10, 2.7654551845120294, 2.9471869880063686, 0, 9400, 6, 5.4, 10, 0]
  - [95, 10, 2.361631996949413, 2.547428766358222, 0, 9500, 6, 5.7, 10, 0]
  - [96, 10, 2.864705679266865, 2.871862149789793, 0, 9600, 4, 5.4, 10, 0]
  - [97, 10, 2.4774459134055684, 2.7789391317594174, 0, 9700, 4, 5.1000000000000005, 10, 0]
  - [98, 10, 2.4940669380785976, 2.597398209667062, 0, 9800, 5, 5.1000000000000005, 10, 0]
  - [99, 10, 2.49537450858597, 2.7092727048886482, 0, 9900, 4, 4.800000000000001, 10, 0]
# checksum 5e183de40b291ffb
