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

rng: 15961238446802044120 4676079942375649514 2739167991780774293 11603341555150105886 3570191996504233253 5285982663502631723 16983188445747726919 15955030107861880242 17219968583679081213 13745524363635704727 13915062812428774500 11508808365588552920 1728172880467867027 18257225737456356096 6925009422236423112 10267481643011196299 13508211529328543549 5861454038668814537 12590836562555634993 657370376570982111 4410988160670833170 636168930888414202 4068324052251861676 2551854886870267780 6421497212697919171 6376535654938151343 6572610553967920424 8617744955696672075 3038934761925025647 6930311263183580367 9192001607155437077 16143563655362219728 14254404243615080985 18166783977943496061 15817655704525921450 1573008601680848214 7588724289146880002 14013953488111396922 12270836355942879981 10865010946919839327 12780571715756803526 8334001698365566892 11685006384502208312 11727834807475901433 5669438225493769428 14791305467790149786 3179180047099213721 2813814548573877553 404584742287024031 17702096537406249617 523192783687384644 13342064731904336698 11078824869636528239 6540892004643405126 6923975549189766799 12818227658163939967 822122341867274212 3779619704087617857 6353400732660290535 12640792338836997196 3481058265160990372 13762831455287423548 11013071021595671376 8886927916811129040 4595309491582168575 17479151652269360335 3788915334259169932 2092901564390616902 1747733901277311634 12442525459301665674 11539721278809252982 16419380520860953201 10276431958802313587 13174004215568648582 13637691403776361362 4801028340581753794 14836384586588369248 9465470162918405134 1356710917996227720 7981864605864131612 2147052033861140452 4647547598946515445 13218391750632266697 4696126469877952197 17240626523913014787 3311977185218257463 4288709477565995845 11244758062790544252 4606086695109042435 4292609520351572276 11192424458617535065 2688353315829367872 7611852536053559020 16420142052110195743 2704122123353366261 13684856243401305943 11998364981062346596 12328813894164227283 5872691007809744833 15167241876838970330 14708753240920841955 3286247532320059241 1174296814474105116 10856165551226559564 16990035962051117424 14247993248750866359 9460002782920645818 3730283404541533310 16992353075028156162 2088571409768741637 14107332396374493806 7266426200962188683 4412432714439020095 11258858290930516413 6364680490376287874 12084502594170930216 13798738686852576560 8112787361159495399 2113390441810241621 495903800514846666 12742148102527079475 12784015075732007404 1059098067424068506 6561081391703668184 17613810147476006811 3223494202807801350 7773259068644251348 17362746121154684909 14019679466383320885 5930744523012804304 7470111798245661944 391039000229840181 7243853051520703000 1491221263001328169 7642770320063027071 3609857233397664118 18137466720064275060 8965245096951061783 16323326861601429760 12098407309950010863 6619678564783286675 16914322750137581668 7797117551498223954 15506744711051514609 16779650083840209900 10885689231268065502 6587092942099629985 3100675841813246658 12105132781860279196 13763903227732716179 8908004432554453703 3414182828076901058 2503834919955229109 11260578919855005875 5294711973028848691 10168196191956865709 12158064363033771614 2388018759290400427 1316224956247750812 10364469574934233728 1514918134602656984 9313402366018894697 9798443648758729117 8685312112106242939 5458077008742517469 11000593984295660375 15145790477541314055 5048826429338877290 3864499157981236350 14176412185137230138 3614264679339096516 2864651673655691932 862258843303493485 12708117025501046163 1663824326885003925 17643982830515070583 8951940108414305630 17676014727108066010 7909708317851514227 16089112094992040080 9039683551464212547 15299746367157264523 9508210032075361314 9789309199744202889 4112876581930183341 2095436776901547759 5490771880610999460 7795017634777873827 100372980382932897 8735596686478818779 17927362456073892964 9054730869856015875 3960139867688366789 14769233965748069848 14753293000424411952 3207626253912658510 7411151684984828891 11092492079620969403 7798362955362886268 14198561414838892544 13007062267103711475 10140003263163691281 14519773458305328714 16608829329239634134 3293483483344927976 456689142662627519 15684550582210706819 7523454023056200525 14021094347817653263 8890094629308813839 8820067252983951652 14727394850958939234 18431105121484674403 15204169475582062728 14676705848930337168 2854372870983747367 15145852768039332125 16146598935647824291 18126172738825683755 11634049085213244825 11740260042561733842 2297249744982326949 3530663284562535596 2659396922793153370 15698286883998314429 13306356376180565365 6231079112498961202 8121279547294979420 2111986156865779898 8807416068249763728 17857469013806155047 13535934391597743568 17107959220450827544 3088318403285593780 9745976315430160750 15504239420142715361 10118982309481235082 4712339265126989187 6118960223478141324 17546511521560449711 17268792402672038641 3843549181077988587 1166996343967400649 16304594076988122845 4399031797566736283 1060519345586435961 8227706245962303733 5658073518129820097 5122477541377042446 10341893846355706861 17494635616984983598 1789886324069101853 4225096059242606689 2953985629909329483 3412048554209718506 12825614033843581584 8631917100128750836 15990631712145383738 18128064428068000963 8099108004362804019 17286031551229648717 14476549437922945918 5210331483624017310 11829584304480395075 4139300074368208148 3870074247498014981 11727848357141286744 17379195392367240555 6456474778316780639 3331023026334018838 13021139701432254442 15933542434145348488 6600460768877300047 14691326822805641445 5271659209091661542 5949665471313144253 10019377203443595367 533265070548697529 15088382588841422737 17306758233045352464 12361414315093966966 3005067949644983067 4833818414522895571 9220313390831825410 11357651008369328241 5214176892593722110 12064313262639668240 896251084100751346 4045571624284790473 18133799579711963880 18224004072999046458 18405913167551111729 1743974801294791633 13727901273013401815 18257687534261417763 8589722370060327669 1334864434897750955 11821360707640136881 6786752012917286271 11721333861893008690 2715739536398181883 8152547307382013745 3320138622204204945 18426277443727084885 647094511074394138 10482615978809683817 3105185734411122598 7151108782227819205 739135151160832836 16865789286939813028 17459381705515840631 11501741978092654785 112
next_genome_id: 10000
next_species_id: 197
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 6, 27], [13, 5, 29]]
  splits: [[1, 5, 13], [1, 7, 11], [2, 6, 9], [3, 6, 12], [3, 7, 10]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.049666407385901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.828419525307143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6530092287151885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7474138131124004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1459363639097213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5267830422823085, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27406825624709313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9064329869190466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0478649698271716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45561591091156406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.191300796997557, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.25472546779451277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3684120897265317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3330474199376203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37231468126753053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0229229194629985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9735634245520146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.816386567154554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.813811465832257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7099919800127492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8083402595960586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29520585629040336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.937222524146344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4034851953336529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7117833210357507, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5050318440621377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2376884956345777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24151191044430137, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35903997447909186, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0963526636860335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4120337749582474, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9336650863479949, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2437846955885317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9771682686885586, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1032913026251436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6530092287151885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7401661679638444, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4708046804858435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8082969699365148, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3206680939642674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5619445297796766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.248644997104276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0175676061815129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0920031263677965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4547281183282454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4708046804858435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.287244795184574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.791811997291488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.173928928133225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12295175586552531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.098149108277478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.515553264030466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5989899328245524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4708046804858435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.519516658315621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.456933674325598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.791484750211489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.583986490651532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8391937843732238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.945718845024608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.563191488954244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4708046804858435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9263760789507893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.362800413323995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6131100730745702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5980076042591123, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5417771874421644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.576704304496373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.004258071547924791, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.800460752175579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.70682512257487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3447566422163857, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4526441360423262, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0749882928103554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21912626298077617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46676980131407464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0643617796203857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.937222524146344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2024446289666435, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6793436228634502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6010802731115136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40659657789460024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5550717412740735, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1177318183639873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24041540292121144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.458210401921846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.25984944191972825, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1534592394717726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09954496195234425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.949620503660328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5351129956118827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5008752426955313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11531206601661614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6760002683441901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2526745723262727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.578329429885017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08582029960829396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7697442377867287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9951293549236946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33612525674641824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08424554717626609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08815770592807662, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3185288030948389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.565610611878801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.1003607826157875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.042072571949905824, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.079416737079788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.187593009806478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9957018336348957, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18443886298346787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.321898980450921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4963019589527793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.7268537407783167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9315551116112797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30007487465382066, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5612931591022934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8272768256819782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.050853347572174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41864573338227873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.275881678000023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.13447859892826, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0963526636860335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33945205126408157, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.487329979112375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9700034316928585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6111843397939745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16479190220179124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.670655881075117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07597850898713687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.155397752751391, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.774027081571378, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.478087714790837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9646474610748317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02016969412148706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3782976384105088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019541350241365496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.275895845878607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.013998290124401735, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.937222524146344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.978069385687803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13274858385937438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.239478849680468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.7122219292284484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8800273554735982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34526655627979697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4818287117792987, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4483871014081406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.131899359768397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6530092287151885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2941814390084811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3690835955050864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5279932278055053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1709309941600768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.196334638068907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.052152080145979, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8086945139955319, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.563021808796973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21912626298077617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11185478384988672, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4308107547376522, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.17138615001231, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5844336188827461, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.937222524146344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.809054721059417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3672116626533692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0963526636860335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.197984911179106, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.950141394700956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.163785808452086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7289591619227953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.010355824893068244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4835518145682958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21912626298077617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3777653739539418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1427938243898248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8598909802028123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6530092287151885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.268147471300595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.535741379516675, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7813115753030384, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26076122189921747, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.08813076680037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.882112077604803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09000273698863448, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.147099365109434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5459970209442728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5410230365082764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6100993132607093, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.696146563700475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7932190567082366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4962834324308256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36199044768897887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19216233210862066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4197500035460285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40769494376192505, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6787094283197167, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8190102707394864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.541467867826299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2768599037305413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15675921666621284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29295538386360387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3294802779294061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4577917181643596, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6128695248830462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7366654436858189, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.34300245877261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6504330357808428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11969890358747014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05649887120990793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.575014300552111, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5705531898115301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1511137858354663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4923253012622646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.42284161473527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7750676982313858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6801305367321461, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0762738006121326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.897439614950479, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5703197444727706, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21681211286521185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.32623342477237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8426119559647571, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.30724889273202516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.517496476070369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6688081115114346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694916736866046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.252805776676716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7457481121830055, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.356954386269919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -6.043749489937544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8571010772774965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7457561578217567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.793740138059909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8107548112464558, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9928035757731706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6246718600922064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8467355495819602, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.079663742406537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25340167956120374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6977221440177541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.125088167922165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2249391398254041, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3450312314431443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.350099947707086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24560832829270207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14162221399936092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0272317322190887, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3467607210528525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9872603302457807, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.630445049282805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5526251704222584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5616073515955924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4650657020230272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6522369982705136, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.526815736955632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2124187486133542, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7813234576479899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7103895364364173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.487021796431459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0694055318717166, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3167850952570532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9257758411570616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8225152638510456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.4346140361847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5718415224702567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.126212401527215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.208030965125835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6926689151117424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2045520607843114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.197472899716505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2577559499509454, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49615062888222294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.305730028696839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6223493848268394, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5820106941226734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06956388405191283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3216510772192833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.12192183751499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.658176921460845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.137149499188041, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23991093066527758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6958969053194266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.487021796431459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1183308835086292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7852622362422288, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5267915832066896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1805503906791976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9951910475710208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.655190083147706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24984707442347084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6606809176802984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8616729217025321, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33763003067112485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31065386268267847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7970653313808942, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.421444623579432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5984141270013297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0502303656531558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.70583023443216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4360584788254829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9667190854169946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07706755582247335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.752857113785748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9441974434086535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8209114393542456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5126666068708081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9257758411570616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3584642023996555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04431467918172327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10985461729067669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4500101169171278, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49338484388000475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -6.180041326884728, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.373667956224903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0273942998206707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7982698228963888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8184563243381092, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34118427603467083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7514560837483428, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6741268613171254, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.775954674517486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.627708342694218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5598999316775763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5100067323689009, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.696177252870162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7163841912205746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4272348518246225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8491322416776792, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5489527649277988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6044977186429366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6420069314078172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42694597430363135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4138913159247475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7994150819744353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0714160313841845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.31646604293735703, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.350839508254527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8334160999331666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9194659454908392, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1085587359743605, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.70354712764833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9257758411570616, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.96133625321027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9537599130408579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.145722757543819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15719209892259217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.186706841006586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7933363249377834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9501961159087398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.089137039578409, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3006316054929509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06548160836645822, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1516429403261692, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6984400644799615, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3663094994854306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6058454323302571, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.778435245902603, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3581590110856605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10243988032121276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5741240713232034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.257090738382147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5503175102998723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.987683466573825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9407454151733488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6487146910865664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5855950516695733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5741240713232034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.75591648163903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.231536608829957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.11751887760988, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6338822223860396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4236472164117646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6748595936780731, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4574641743519382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8166200857047283, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4472920392786783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5741240713232034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2101773539147893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.784559364624531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.987683466573825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1520002186053524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6338822223860396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0627205505936064, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8188667455907449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4236472164117646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10243988032121276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.47253871650971524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5741240713232034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.257090738382147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.75591648163903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.987683466573825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1520002186053524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.44733599184259587, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.291776800210018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.065668266690328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.257090738382147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.72264151993036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.5979797363785195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7712895036444543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1520002186053524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.49881124957907064, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7253221271046097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6159514338921638, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5297991625810083, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10268146369637132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19354204811055128, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.174954343016018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8488617693357663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5128083189226358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4969715938337846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4264093565786823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7592589496243097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.810078890214133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6338822223860396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.137810610619203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7849654145571243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4236472164117646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10243988032121276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7814281854744731, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3515557630010329, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2251611240384716, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3224812598847369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.75591648163903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.987683466573825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8000838095221354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4386846227889283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4661813211187025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.010011168470097, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1685841545718278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6603599397464424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6608024999418662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5528402715419992, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2993213777439292, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.778469620782187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08151436128572653, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27090376375182623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6873013716171856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23353126993447967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9603272912951963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9875832689325796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12772091379208872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8719983818302953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1137676456276373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8364125477748917, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1469175227778425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.044314477447559, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5609919247103377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9432653254816085, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8990093600861107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7867967492847736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.278471795599636, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1469175227778425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9432653254816085, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.635889446128459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.318814631784511, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9961657417264589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20825819298874704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1151412721725589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.418921243871474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.596953603904534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5778181616419025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1757478229886663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6063085552779972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.596953603904534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1757478229886663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.033242062307590664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1443843260277196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.770481996713511, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.425176274982108, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.4762636276067367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.913071782117252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8762575610195262, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7466019500105565, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4049109587266805, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47907215885855714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4884524171427833, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.058450023850128, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.122257989389644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.024482714177682552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3743986460780615, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7643799802893942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.055519992723929656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.067741807250187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.398635395636794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0492492547063414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33030217820982954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1757478229886663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9837583381317245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03775293695355586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.596953603904534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.6059353192493866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.947170687033053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3506143472790581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8746592688309506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3274776218519143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.9021764417454112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.4047187910553305, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27648975247177887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.020134477624428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6364603895353467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1757478229886663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.579255598948771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.557337732015514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07867953446162246, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18626023656984753, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.8098089978138576, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48569380745534124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6616207321546216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9383566118777137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.655836921910603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.678795418234056, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1469175227778425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9929898096365188, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.3943770654909695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4962512199533889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1757478229886663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8990093600861107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.934205772317408, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.725110349951379, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.46535336993952325, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.851601602404528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07160870388837826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3672357584952515, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5159327723609016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16058583855885644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.732762744620468, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.858064849019706, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1469175227778425, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6868941580590657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9432653254816085, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2684121947249554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6987221630019183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6033965487914577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.188069635674167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.7261219303224635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4159716606486286, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41584731058156066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7452670175820654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.082852672592352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8752975147202036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.393944783184268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6722252586079382, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9432653254816085, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1552551386489938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2808179856292793, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14643126842498128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.033103165886983366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9881425856795947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9187104005156362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.026307304933014, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2910845715541956, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7009602327610018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7090685477220784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.596953603904534, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -5.148823118007917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.655047304985465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22891776867070757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819409069257937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07478432427197595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10767113971747438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6234435577479326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.594749707173359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7917109300230796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19164502409427508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.518361760788023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6743322794101861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12740838424553858, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.361780602650346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.158005425257576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6488689086066776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.056859475097575475, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37602207743954863, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.183713549853726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7173497514854743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6537829686059157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.122355407603818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5093709424746934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15729892307355509, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.145710667707548, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5765674269534915, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.9094474454812764, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5747552215439946, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3225086035476348, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6232044669497654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3693497515437119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08303000360506341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4967213127380794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10491105622253882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009858101518292917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1327058883325005, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.292937225849558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8990369247608778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3490624007706207, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20244527037782595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009858101518292917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9343088489598811, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.543215822935903, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.362592669626097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.8672745329594087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.662869512080623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32200044860860677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3490624007706207, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.506695445449529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11195058721756834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6254625979805872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664926446975177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3925325753131166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4370041853558435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5553951855323842, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8003452431774258, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9079268183399403, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0426686542658996, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0013367804432023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8802544816592819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2431734536842654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3316999138682419, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39580687201642273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4307543408389504, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12515952321728205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8107038020357479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.775087893132785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541463174756287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0426686542658996, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8802544816592819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6254625979805872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664926446975177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6783398657565807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12515952321728205, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4491815887130771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541463174756287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0426686542658996, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24673319983250727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10491105622253882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.014654124506297331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7417048602209375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1265860717963543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.362592669626097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3363049356130663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3490624007706207, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9960349196190172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8802544816592819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6254625979805872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664926446975177, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.39580687201642273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4267329742759407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19945457567596916, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7484948471007722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3080101555974144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.3079256877085035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.541463174756287, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0426686542658996, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8493433418965775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2098019507594606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9767820786720938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3641992011280133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.732900919017268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3988634366667857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.362592669626097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8622051785957646, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3305148387635692, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.559466632530147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.159044812419353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3975943826921604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.043893255572568166, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0554629003293672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7281046835908658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06021040954514317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2658484715329319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.349198603731005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6652738297833785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7341084305712837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3105300253475569, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3071519504175795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4873751890442537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5506591734996993, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26315775043399087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9663284513530233, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8742034086419299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009858101518292917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.147732543545203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5024077574052004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9991639760875277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6079617115801632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4678810974471569, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.362592669626097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5306160751598226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0628054034663459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3619726174639923, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9759949629444671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4996380160703917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39258442006317396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31421697888000244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33623217860621646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049890087375116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.835797227892559, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2163155079383126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36353998809813814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.7066818508296797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32268088379210547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1529188148630303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3768950777071126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4134215593958756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8529313262713519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9825091083750892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5818866117524495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.1322959861966675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7830865221747008, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8551510075960682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7520483578794108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40721160737486106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7823228019804427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1671133696541713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26694609547628945, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39258442006317396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7973175533494068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6312771704267595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9261717085680432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3346373351475325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9825091083750892, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4755512818196568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.972897705401542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.395719437969916, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.27554663990084, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6396274698334061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6436800645839869, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.201814195919901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.6729026366484643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14648763728027386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5848469042107477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7465603152409476, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.613479525485696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6058895863530307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06294306088260093, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6480629598490548, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9759949629444671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4996380160703917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7979834432253212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6302052223621987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5865993149769138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31421697888000244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33623217860621646, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8471376740403701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2952402699325507, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.384099490567879, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.55392905294434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6987147681507904, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1319908752717565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08873372557503045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4045285362541147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32268088379210547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.018587655863819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3768950777071126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28955650314003173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1592369735673, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6984955709967524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.049890087375116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -5.2885406007345885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6644804083776584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0186782640740908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3895370395032447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43372288902302114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2066572649218523, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.956511453216909, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9123816683640413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120826227591669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8594408625068677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5993183692231492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3708614940982353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.476193347427926, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15747421524283456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08577377270201303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5658729516590182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.237233940979356, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.503379729016884, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.342743883313591, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1941030134414785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475276027336442, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0545568256257556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5306154096322513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7645769020225457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.277835495473145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5586462426603627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5385126945380837, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7992571147187837, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5725821593143758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9195261052583623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6024070417713925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5120826227591669, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1396799635912993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6729664873709664, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.248137676459124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0734442769578916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999379697246639, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6383127372073485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15747421524283456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.08577377270201303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.475483023783516, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.60128997972456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.107794524509242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6844419599738476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5398237501018684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7835075152108169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7535439274336133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.683772818407133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9613816294015988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4377387467744729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0006826209820034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.421008523142995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.6564901890999537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4115111779165864, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2275913719548754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [9900, 9901, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9967, 9987]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.718765992994222, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.6824627121891504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4201777024321403, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.2831371038483894, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.44107754898306994, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7488839856898553, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.0485731324410845, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4582945319601717, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42454044071672464, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.661719815475488, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.709659700143128, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5451387919835304, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0878118200782803, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
  - id: 151
    best_fitness: 10
    last_improved: 88
    created: 82
    members: [9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947]
    representative:
      id: 9828
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3417460653926465, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9867162174205124, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.102222912966379, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.0285346057790403, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.24177664312458802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.36487809109234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.13536204575251176, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16278141697694082, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -5.59870329266459, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9606393718622671, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8167347227897781, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4344128329320034, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.39692013169212, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4471295470669306, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.58786836385555, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9579559457080971, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3983456872352744, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4227893194379204, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9701416438351669, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6605275678097995, enabled: true}
  - id: 157
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [9948, 9949, 9950, 9951, 9952, 9954, 9955, 9956, 9957, 9958, 9961, 9962, 9963, 9964, 9965, 9966, 9969, 9974]
    representative:
      id: 9853
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.130523042643126, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.1445733922480095, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.5774842911529543, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7945158764785353, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6061407400534221, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4236472164117646, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1605875487990166, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.0993738091923047, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4946989661425891, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.966991478116694, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5639763119245536, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.985453147379096, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6344680072033649, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.531983518596937, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.244163680443881, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.1537915515462801, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5854867765233065, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4103499054692743, enabled: true}
  - id: 181
    best_fitness: 9.487840415719205
    last_improved: 98
    created: 93
    members: [9953, 9959, 9960, 9968, 9970, 9971, 9972, 9973, 9975]
    representative:
      id: 9849
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.508526552709526, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.212160388270053, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.144486334637571, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.652282683435834, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.030756958483227625, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1113035821427047, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5710666941839788, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.3876127961024659, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2779274988615279, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.10059453904320237, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9106828941200187, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.406427894609572, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5853487982878656, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.10113597802756336, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.596953603904534, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.664942613423131, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1061104912543573, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0790896387731994, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.3711040818466549, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0254346411149684, enabled: true}
  - id: 183
    best_fitness: 10
    last_improved: 95
    created: 94
    members: [9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986]
    representative:
      id: 9859
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4927087567955666, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.992013840543514, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.597762370467399, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7728098105409167, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.27363412654106684, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37365787781798354, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.10491105622253882, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.39580687201642273, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3103949206547998, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8787242980997458, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.29745340524866926, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.853536786172821, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9674514014533502, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3024788296551927, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.745169244930835, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.7115102301523026, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4462469834683436, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8650696007289589, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3441664487376854, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.105107634524443, enabled: true}
  - id: 184
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [9988, 9989, 9990, 9991, 9992, 9993]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.9477386238978225, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6528700074308151, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.310675070342949, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5557359028768778, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.39258442006317396, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.639810785938649, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.018587655863819, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.040840035173748096, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9261717085680432, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.48423665316257714, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2509548943149901, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9825091083750892, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8117042742585177, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.293683384711806, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.613479525485696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5229160080328918, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.395719437969916, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.44823767657438, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6623977255307557, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6436800645839869, enabled: true}
  - id: 193
    best_fitness: 7.4851045802250855
    last_improved: 98
    created: 97
    members: [9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9897
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9615680587942481, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3807943602786508, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.5843622664056776, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7098685750055063, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5120826227591669, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1396799635912993, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8859968172355517, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.956511453216909, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.036301281949822, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.086178324742464, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.676909711283116, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0321708685723177, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.387856313652609, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.21355623867069445, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.531759394069827, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.49597208219567, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.050840275084084896, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9607791392426657, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.152944689124732, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.4631086837126002, enabled: true}
  - id: 196
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9902]
    representative:
      id: 9902
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1459363639097213, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.4062925817710075, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.583408896909274, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8213544743899527, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5267830422823085, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.9710176269984396, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.379198565345105, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29379192283243316, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.483010912619873, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.27406825624709313, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9834831527360568, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.41731620974361255, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.228143036694037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.43032997657126315, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -5.9939600139394695, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.8871639060622005, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9064329869190466, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8578029677104388, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.0478649698271716, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.40113607741367446, enabled: true}
champion:
  fitness: 10
  generation: 20
  genome:
    id: 2019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7625021664554743, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3639663222242833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30907474595034906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1714702237094627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2995259999211917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5501033366987219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4139740129609437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5089113933608198, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2523107751757043, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11310942717886796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25787438030340837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4557498263600212, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3063236777016495, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5248756354710642, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.182537430528558, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6709326340321746, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6015706012610627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028828556663967997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2304738994352153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.398670246200381, enabled: true}
history:
  - [0, 4.234989716942021, 0.17034385872408575, 0.7575190326767167, 0, 22, 4, 6, 20, 0]
  - [1, 4.234989716942021, 0.1554905842188121, 0.7135587545220862, 0, 136, 4, 6, 20, 0]
  - [2, 7.827211550133564, 0.15908942586948435, 0.9112372828169166, 0, 267, 8, 6, 20, 0]
  - [3, 7.827211550133564, 0.13443951304478177, 0.8271157146020148, 0, 300, 11, 6, 20, 0]
  - [4, 8.009208831956085, 0.4473851346790328, 1.493164654008055, 0, 445, 6, 6, 20, 0]
  - [5, 8.009208831956085, 0.45332889397803666, 1.3722857136723985, 0, 500, 4, 6, 20, 0]
  - [6, 8.009208831956085, 0.5288352610927225, 1.2979376124165607, 0, 614, 2, 6, 20, 0]
  - [7, 8.009208831956085, 0.4394639623516162, 1.2202329428104388, 0, 700, 4, 6, 20, 0]
  - [8, 8.009208831956085, 0.3517122130016984, 1.1198678465702407, 0, 800, 6, 6, 20, 0]
  - [9, 8.009208831956085, 0.21860560585005925, 0.9629529738995964, 0, 900, 3, 6, 20, 0]
  - [10, 8.009208831956085, 0.5551525199135587, 1.1890073935742371, 0, 1000, 6, 6, 20, 0]
  - [11, 8.009208831956085, 0.392023631158053, 1.20312982461069, 0, 1100, 3, 6, 20.01, 0.01]
  - [12, 8.608318368858571, 0.7518419793497624, 1.710882072699932, 0, 1266, 5, 6, 20, 0]
  - [13, 8.608318368858571, 1.2388453867844973, 2.0020519397685774, 0, 1317, 6, 6, 20, 0]
  - [14, 8.608318368858571, 1.2122545977675365, 1.8697636327004286, 0, 1400, 5, 6, 20, 0]
  - [15, 9.627467851854886, 0.8068585508024241, 1.7801861644544588, 0, 1547, 4, 6, 20, 0]
  - [16, 9.627467851854886, 0.8453002652215492, 1.8046774392313372, 0, 1600, 5, 6, 20, 0]
  - [17, 9.627467851854886, 0.8584415175443958, 1.771050398897227, 0, 1700, 4, 6, 20.01, 0.01]
  - [18, 9.627467851854886, 0.9719336609509329, 2.0249703406844066, 0, 1800, 6, 6, 20, 0]
  - [19, 9.977074572941886, 1.06579262665091, 2.300791386644436, 0, 1911, 5, 6, 20, 0]
  - [20, 10, 1.177736708361087, 2.5052223225209485, 0, 2019, 4, 6, 20, 0]
  - [21, 10, 0.9898277729137631, 2.0617531598295398, 0, 2100, 7, 6, 20, 0]
  - [22, 10, 0.9409167857013067, 2.1664703413981017, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.5589485374244056, 2.731570402350816, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 1.1188696905952318, 2.58833845516943, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 2.318948395416443, 3.4674212409896303, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 1.6294084996293834, 3.0252183338922283, 0, 2600, 11, 6, 20, 0]
  - [27, 10, 2.212085665743677, 3.5079609741237014, 0, 2700, 9, 6, 20, 0]
  - [28, 10, 2.1485047869043794, 3.457455666276615, 0, 2805, 6, 6, 20, 0]
  - [29, 10, 2.656119563192316, 3.9193334793094956, 0, 2900, 6, 6, 20.01, 0.01]
  - [30, 10, 2.0228650282091154, 3.4429254216245972, 0, 3000, 6, 6, 20, 0]
  - [31, 10, 2.105204390018794, 3.535537925762798, 0, 3100, 6, 6, 20, 0]
  - [32, 10, 2.2135999313520425, 3.460542741058109, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 2.0122793396435683, 3.398343017336286, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 1.401224919987242, 2.8249635545306657, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 1.8713650964783581, 3.257820899358052, 0, 3500, 5, 6, 20, 0]
  - [36, 10, 1.9163741723070111, 3.3357878619895134, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 1.9582928071912877, 3.047841734300755, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 1.7145349507021832, 3.16559209131281, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.508716637450152, 3.5077412245062, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 2.032391441645263, 3.4459785684477566, 0, 4000, 5, 6, 20, 0]
  - [41, 10, 1.5976531325635208, 3.0894652275440997, 0, 4100, 3, 6, 20, 0]
  - [42, 10, 1.5328250909812475, 2.8103107804765295, 0, 4200, 3, 6, 20, 0]
  - [43, 10, 2.036410583879924, 3.256267938148021, 0, 4300, 4, 6, 20, 0]
  - [44, 10, 1.4702155457607342, 2.690430629131006, 0, 4400, 5, 6, 20, 0]
  - [45, 10, 2.270013413197105, 3.2807220150460243, 0, 4500, 7, 6, 20.01, 0.01]
  - [46, 10, 2.0581896808368265, 3.0209946398637344, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.792215500229504, 2.935831098899912, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.4392552237685696, 3.438278475336252, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 2.667567796167528, 3.6175050595525753, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.9521538771331044, 3.2166081684810144, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.8425874540868852, 2.979880437185082, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.3491854489385875, 3.439412162727495, 0, 5200, 7, 6, 20, 0]
  - [53, 10, 2.5330505418323, 3.5705890041131148, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 2.567329714213223, 3.4220172042275045, 0, 5400, 11, 6, 20, 0]
  - [55, 10, 2.60468998666233, 3.3579808027334157, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 2.681821887905128, 3.611284427068814, 0, 5600, 10, 6, 20, 0]
  - [57, 10, 2.153333527138626, 3.3055483117312785, 0, 5700, 11, 6, 20, 0]
  - [58, 10, 1.501368811629669, 2.8964720482742496, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.4613709589261188, 2.8852274047411277, 0, 5900, 9, 6, 20, 0]
  - [60, 10, 2.504594132052958, 3.3696080086371345, 0, 6000, 12, 6, 20, 0]
  - [61, 10, 2.4924502847921106, 3.605602913280556, 0, 6100, 12, 6, 20, 0]
  - [62, 10, 2.239196116506569, 3.3376581233273686, 0, 6200, 12, 6, 20, 0]
  - [63, 10, 2.101600511456863, 3.23964515942007, 0, 6308, 12, 6, 20, 0]
  - [64, 10, 2.477601943885196, 3.4890310993687477, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 2.454434369533763, 3.3316806168337028, 0, 6500, 13, 6, 20, 0]
  - [66, 10, 2.6597876277541945, 3.4295956707971373, 0, 6600, 10, 6, 20, 0]
  - [67, 10, 2.607763272303248, 3.449460684868345, 0, 6700, 12, 6, 20, 0]
  - [68, 10, 2.982866083612292, 3.8306156851487536, 0, 6800, 11, 6, 20, 0]
  - [69, 10, 2.9991299848924986, 3.84118846556907, 0, 6900, 12, 6, 20, 0]
  - [70, 10, 3.3151043039320753, 4.003047049964148, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 3.2338292992254547, 3.744676583547986, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 2.5990809799748202, 3.6184060375189597, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.2773894895933924, 3.4576123990717256, 0, 7300, 5, 6, 20, 0]
  - [74, 10, 2.5465705155642273, 3.5661649968072475, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 2.362975341915037, 3.3355499426485316, 0, 7500, 6, 6, 20, 0]
  - [76, 10, 2.4307094339874045, 3.739418294783882, 0, 7600, 6, 6, 20, 0]
  - [77, 10, 2.1529289375637775, 3.5345654677535734, 0, 7700, 8, 6, 20, 0]
  - [78, 10, 1.7226413964776064, 3.0415241698490814, 0, 7800, 4, 6, 20, 0]
  - [79, 10, 2.7295005012926, 3.722267046903419, 0, 7900, 4, 6, 20.01, 0.01]
  - [80, 10, 2.0011843015234105, 3.3344171263684577, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 2.393036868400733, 3.4034267076002758, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 2.8243043870895512, 3.7228975392879615, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 2.640513466416268, 3.31538386977844, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 3.3111453196220237, 3.8819113266528715, 0, 8400, 4, 6, 20, 0]
  - [85, 10, 2.9548039999794447, 3.774253632169361, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.744505753492999, 3.5983337382480642, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 2.9137651311118593, 3.7759830535345453, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 2.303727036196574, 3.5316528947908905, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 2.930371170730021, 3.9800025472318827, 0, 8900, 12, 6, 20, 0]
  - [90, 10, 3.0936030901484406, 3.944587200802419, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.9624694057371606, 3.507956449572847, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 2.390900279081742, 3.569137985539309, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 2.326735173363079, 3.3107702944487345, 0, 9300, 13, 6, 20, 0]
  - [94, 10, 2.5364016944591175, 3.3054152107150783, 0, 9400, 14, 6, 20, 0]
  - [95, 10, 3.033977231416175, 3.7889145449137174, 0, 9500, 12, 6, 20, 0]
  - [96, 10, 2.3900040748150615, 3.778856308026001, 0, 9600, 11, 6, 20, 0]
  - [97, 10, 3.40390107182908, 3.9895287342845567, 0, 9702, 8, 6, 20, 0]
  - [98, 10, 2.688798335524277, 3.824236370848861, 0, 9800, 10, 6, 20, 0]
# checksum fnv1a64 3f45a284101b3bd9
