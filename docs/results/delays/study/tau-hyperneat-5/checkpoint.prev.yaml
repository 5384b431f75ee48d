taugait_checkpoint: 1
generation: 9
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

rng: 3825655410340166107 3953128161660159613 7000033061148920941 5169202991128519956 15753191057622038088 5824069291881574651 12635648224516661475 4485560977574257733 11312537279152724615 5030013835136074699 2155373206643121275 10382185757772294684 17189308864291741719 7744866547753871547 16012579321955367307 17355964605035099835 12945321677719271120 14451812990874987594 3793710230988198282 3771907803240740232 10263284811345779846 3783304652498652411 17732099991259134292 15242721915350162190 2154712094365748512 16910481754254529991 2758648723856511465 11661771276736151300 12514612586330106477 1976562175694153660 5836554458320539088 8999038737110425675 4115085938645671239 14398690144967572650 18106812003571256916 5327528015702407850 15667131461236919625 5413170186834254036 5844552390818754848 12747095159869256413 4445672301187279716 4501823355201563289 10704506547825111297 12146102462255111978 2988766869351101050 6246060536447745545 11882813728947286702 12096932453529736080 9090456851480860889 9544131753438772728 6207534783156596161 1701966979946353622 10020892181451010517 4226497214844116562 4332361097420280199 10356787923693097722 1441748413170011121 9166317608347826387 2184411803635753665 6954507778745709161 17791228709637604512 12559461571724733351 4999823810541783650 893522519221641134 4649563066048785164 13630175650672931421 16295200253099851947 13671748545380975400 13611039483865989654 11088626867089016644 10596901602546333045 5721227191076562240 2830492965826580553 6190963034802912631 14395612286393868910 11492693445862015940 7820751206337861013 16903753585514879369 15230498192780536382 15596408255766279547 7146572136887463249 17088967350761945046 6471883426517661663 14287739015998865867 8428810753152387059 8317394166846656898 7678274706380083190 14650720393036504998 15035247873589751970 13780883553720655046 16605432156176730780 7652920120399938626 8873756243441472537 12104784642151763987 551034638342794253 10528052449872554475 3382193453471165949 14707040806376226279 14621292699043314124 13557917979686170095 18078192940202491745 8310059346160573363 6874007795983001828 7774612449822609992 16344536996151691627 14788310765873585269 3444605988721500792 10477267797875765676 430690909943446356 13008011042699798487 10017814250071593202 11433599582260457407 396185453858580838 12624211671431065722 15192886496413154736 14143019821586358154 18238575220805963757 1154412828888601579 7811250068785098043 4151900678616910862 2284021249001961911 11529104435767401418 15412584826969962255 16165550083517513711 1053549023146753671 18123947160465063971 12682597870984235633 3112331313626482429 17403191344520183563 13159073705794532900 6787052957120405697 7648996688278800985 6864049083966787268 10304315480883296672 4745701872546426906 7510031729424310695 15807582495010313917 3069687517505853298 972683438296991894 16731028048439465385 3067142139053100926 1260488662077460884 2265260558988616384 10461991530597820497 17432029295079451535 7671796927651810749 14149280811406574937 7286682890041761543 2149533277254169398 3829602824820940058 8794028776364584063 16263430962827945530 3773999751935778813 1612667424923947312 17473079538018189763 8198822535172336392 9540262878600765235 927430093791856062 7161076228658135034 1278808378474501565 3184088498881800994 6129126698367234246 4891698610407923312 15159468529562479110 5831564272809730136 5604130660417942304 818062698302179894 15303717928470150403 14868756941837367524 10336752098867751557 16332287081995765621 8946391823964461788 6366672657324150006 13690610576166469592 11752150608783199881 8222345350931704582 1923353670812016842 5336014793357321179 12481168350097753004 12479743533082116999 15462253218095564383 4853418899498456259 15110933589146187525 8005967215572564922 8036898305313437550 9237818821403789468 3745239998876857982 9606377294198407920 10159318639797121318 501812166251522955 10062088251095283080 3771774840312260464 9355652752990164793 1862817043900158268 11886982005882032409 17871068957613507444 11799559799016771546 7769588301590328593 6385166464917247445 6375400361593287887 13207022726998637348 9960523498014575188 3194501914248567217 2343141029796520073 8066429637315646863 6232815760077150932 3869096913913079378 1303312346697560854 15269350628242766634 17547546922883469372 5936362304641900552 17135302975619272165 12041717288245501843 7769461959659099112 4405451460221101121 14837156553067228475 3818766823264770060 3416867832122133255 15425456487178251027 7331435861483709199 2799554185046016429 8141274869778658987 17860186306401640951 18263696845089375424 8076048000636965321 5143456301418656782 5586443098288840037 2730053749680316079 3343305934728520590 10351826640643681898 10444778366047978998 5836184159705325598 1250538779259777158 8703376078112172419 17269411301577160104 13482470121292333683 6174312982677362269 3234767677727513085 14482767109369420685 3700471721606283866 10178852218951985253 4149020205109087515 11786496540818438089 3547460896561024177 12594173084518779301 3302483606146868190 7891568765947734163 9421956189735094687 14207138792842022773 7624974523942670084 2804153020514140900 10857246651098772796 10072246522319854011 13051656710843259952 13577529279292781631 9613785195140770017 5406465667259292122 17960065471790537761 16874820527556531671 4125852797710294555 8906281716588817609 8230960647892507473 15534759151235140718 906482616558904438 3999240042546346271 8185316188343395298 597748467590688533 11468523104775080958 2506252752217013909 6070679813002382817 3067117495891012821 8198308817540114327 4530020537964357240 18220824506841025499 14046895101970135367 3776311279153778664 3405397360251561003 16426218604224629192 1233422671091886333 2548491995935141075 1540728926043528128 16701066563609541904 16898684678287343391 17688246323944564632 16643633710387280018 16396502361705247040 17145020055491062568 14952138195280769288 16122881456714883109 8475468258294108438 13452982411377010559 17948874744521734991 13033681666083164684 5489329866185542177 5870535471917721068 17943449141836758876 4494463230019711417 8673954468333211798 7277129685776547524 11196553061311272573 4218688112599758735 5536346831057508581 8667918303932976690 14595358989137887280 13059272327718203304 10540526525924844559 1860116222774440720 15681438964543671159 6494615081036074803 12842360084204093282 17962529402851779604 15718751217691397644 5
next_genome_id: 1000
next_species_id: 9
threshold: 6
innovations:
  next_node: 10
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21]]
  splits: [[3, 6, 9]]
genomes:
  - id: 900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44573165599391956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6160092567904232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.016203525797648277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.501658478627657, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.737115434178591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008577831615965148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39061281753713034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6825040218346625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4935842829573396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27892025977811485, enabled: true}
  - id: 903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.799617981642947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1261812990601372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2108117177420459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7908560478941931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9985660017840957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.337181875267792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4346721556045458, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37086666785067507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38325365905862074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10442650625207439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5103108473785367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364932068057159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3580638855215694, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4039700382755939, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1876064791110825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.444066334074144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02989830875752969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6396761396600751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1039291026183708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.431029236666896, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5376218951671878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.96858544143198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.34526685099942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5144508642369895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0080133993281741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.444066334074144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6608121068357813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27839719520852707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.049826450388872845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2097324340756215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2026989185328243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4481967636810822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9089913006845884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6571450351187653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9352102483838971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5988727349575642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3731253047440339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05454957679127359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9373257408179243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5982328574353734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5056932802876282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08937696633722458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5376218951671878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9352102483838971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8862334192402761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.337181875267792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4902203285277449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6401089086669787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.10442650625207439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9009959097579547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.0976716835839295, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8646102444295605, enabled: true}
  - id: 909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2965927806574572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10742274222294612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45610335051214335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8430232551763339, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.098347744530931, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.9020919875734108, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49261819786742833, enabled: true}
  - id: 910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8047439021155286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0080133993281741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6608121068357813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27839719520852707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5131073830166095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2097324340756215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8268002695085205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5925798784279415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9356013464500652, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28729758851305964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8047439021155286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3406090641443915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6709958326725667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5594731781392674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008577831615965148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9049350266948437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3175694694816387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059301612271029355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9829556331546836, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28441434768669827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3048413580032463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40772526231671596, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27892025977811485, enabled: true}
  - id: 912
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44175826495354154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3115291811711375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7034116265260306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3084572277888136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7225193760907485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.019861724988020024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107950587631404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6587975287006018, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8268637228591613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6825040218346625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6944149746403452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4862452349358879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8370445483561223, enabled: true}
  - id: 913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5056932802876282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6295583262878065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8151352485595891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7908560478941931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.337181875267792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27839719520852707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.297919705024543, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12838929437798918, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.568341512770314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28441434768669827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2593032157731478, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.00028069477299730305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5594731781392674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.356560394690828, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25839870224269423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6293251939822959, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5536520749247322, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4008240838657068, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08370647988398067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1835677514048173, enabled: true}
  - id: 915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8635589889174158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3533458446747097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9439465917254626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9420095296847664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4724363370473919, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7879453706134454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5144508642369895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2112291535223027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5797722029687442, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.922973913254147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09371328613780805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8635589889174158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44157413375624266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5376218951671878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36592286355690673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2144399033581466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8057603119212962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7204921813095435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09377921529373634, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7758047688184226, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.922973913254147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7201167719035652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13572800189600565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.85293973735618, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18202246606849104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5144012579052498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2109785921513031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44175826495354154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.256809206830808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11353282027986089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7847212977369689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0284509682994567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.341706862199763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.061529255185351545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5824359046469211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0658373822114566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7130464061226373, enabled: true}
  - id: 919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.001678800425733873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4339186768606882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7038256005320308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2217544503499354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338241284150238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3131623090357567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17034859034721306, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6371158815113376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3096719340944971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1285126703254544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20995081648063374, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.001678800425733873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22841583997556586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39603694321791816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3084572277888136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38476036949992737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7038256005320308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.366693329939839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4653347885015962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.808429977569657, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2119932229593464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6931775133514098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.001678800425733873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0222981042165169, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2440210588764995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4805314250571915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5045519778487758, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05726813824919591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2554189880563533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.847599645462678, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17858141896516666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31038024012629456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3525318533268114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8190677359113123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0730049926610834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44969931322932855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1973688117451475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2108117177420459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.054275249175282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12737104789256432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3656136779597263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6851052241919994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364932068057159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11090294379541432, enabled: true}
  - id: 924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6054175822012942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5338501752785707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04708637485292677, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4315025237221018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1798012086917042, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7936298631239433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8612496072810956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8381101683548446, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35445115400216093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2170453506143032, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7684187079264246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.025615476238599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8808880578991655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8047439021155286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4129105348959436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7502512293078294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7135807052593794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.714437923172389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9493179423724607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6230239513059238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2097324340756215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0595421923216364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6137739112279565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8103387753783775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18820642450997255, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2677080749956917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9911427677078049, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07362191407206098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5634015959590427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6648207590364474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9352102483838971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.781448661956491, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5628254612680883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15543700119679882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41754174018344886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.303150656969204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9114031230614624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6133137076824573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1453470108985704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17901727712480636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1983736411492727, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27461141098925634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.535529320222219, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6006474088728802, enabled: true}
  - id: 930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9878957544764277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2214709188178312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11353282027986089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.422234030718367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3131623090357567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3738171968483399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5997075165191906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5824359046469211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12954771434465756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05601913406653247, enabled: true}
  - id: 931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9616598531461843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7462291932303455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27361546722275565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5698850238489133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2356886336253387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7971614443402137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6663489802372156, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4371615354738194, enabled: true}
  - id: 932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3146684595571672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2192066246743652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0559705956542338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.654151868079504, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7780111232364408, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5519666597253128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.41994631745532, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41013612016714274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4155561543142259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07804899453992886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.451852314868618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07961044575517649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338241284150238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5017789261864998, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1066345938018767, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1589741045190771, enabled: true}
  - id: 935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8047439021155286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0080133993281741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6608121068357813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1788307810034633, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6719325274396255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2097324340756215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3531913494913497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3273581517390303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9069923254629206, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5181741197565841, enabled: true}
  - id: 936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6023020535527557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24926685756523104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.076356411530369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3777077137021814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05723416735813053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8652953945773548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19327066416218597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4902758202789517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2097324340756215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1431855967112432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.06807426675908443, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7139469176747388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9475500979789632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.088938198589608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3763284573538095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.563964936601116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406129486875807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6149739890828225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2491179958970606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8825745867371546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.001678800425733873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4339186768606882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33416439461885517, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8778827477142395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34967451364593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4829235448188539, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338241284150238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6423814158900236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.025464371831736565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9863003551041631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2913427693279833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05169349391231365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8680215727166458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3440143674480145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15271896704417845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06061393340574965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2684296262432486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.090499478482458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9083120431753928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7030947955221802, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27323840233095276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9643690652171353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6606447276104832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8201926220705982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06713407035519536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8525691752576388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2977351854466062, enabled: true}
  - id: 942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3055198217332834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07516103605535462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03232915602231534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.444066334074144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45610335051214335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6871523919562207, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37086666785067507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107950587631404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8268637228591613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0058924262945599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2608138101474351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29470451676042736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4055962152968835, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8047439021155286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0722116596329943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6790310683857641, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0080133993281741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7286474117874542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4598717049927067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6608121068357813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.902105156344748, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.031514780640838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10159626733551508, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2026989185328243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.038941490567007575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8046365911723361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.227511056421555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.040813947156962405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47658493728218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4550773617812167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.102190880914451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9959419301871124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4018609759005765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364932068057159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7971614443402137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4025526423075367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38164995049247447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406129486875807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6230239513059238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0358650427640732, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8268637228591613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6608524464439963, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06080133824662401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2185990032130178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9958657301882481, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08155843358067773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4377276968899566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.675475633873249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.337181875267792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.597339437712363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6401089086669787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9009959097579547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3131101775104732, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6442649936815628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7857198010810293, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3048340008218984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4999793109443051, enabled: true}
  - id: 947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04664777670694864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7976727719136456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18930566504318602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.634676549957933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4786942427139048, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2420857846838096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0681177599848482, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0285228006672065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17672651366282965, enabled: true}
  - id: 948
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
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07113588213078345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6184928726325059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.63081645620412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8336787277436202, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338241284150238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5313740000131273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20306500789796794, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11929410638969284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5824359046469211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08559213891963446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2196317635568539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2633197248575703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17040873375196808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7954926866059415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8599588926974717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8719215100458584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.907120218366292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4041527419469537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3782838842368972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04234675616292494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024588276369962775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7474007134195801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08404641498953436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.025615476238599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46491170931509707, enabled: true}
  - id: 950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008995855309020723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.03539627598212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2600614413822861, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8808880578991655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7134860081022216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19451877974868603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7511662127483071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4498827629657631, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31192505124207337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9072125115306412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9780066703017687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04494238742158322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.42376132268025213, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12186629871240351, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.02827594874013141, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3412673963398851, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6762839751305941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7632651512094445, enabled: true}
  - id: 952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8808880578991655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0585527093775415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1447562461963505, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0588567041047345, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4709854258298598, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4466053442818687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8808880578991655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10343395295619484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.595722911166574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0857103886063206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2302182529102828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12999395824967902, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3048413580032463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.173056941120637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.27892025977811485, enabled: true}
  - id: 954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.800170614369971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7644202783528986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286611809119016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2586335506300017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8590050154482121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5045017012025272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.517654422291374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9103202282436289, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0103624276652623, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.38405068864269687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44696633939719677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3444214438022835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37354855462385417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5594731781392674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008577831615965148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3175694694816387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2563320345195501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0142363678397444, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8586518996663387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28441434768669827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3048413580032463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9029889594545556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2961321415083644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45798981589377047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1597706044542129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3135088487993545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0789535199733842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02444401458235257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4105635448491893, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24826667775943323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22300138391260121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.097779990181331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7215528540962384, enabled: true}
  - id: 957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5737358520973189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7011044554326322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7908560478941931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0714686954786594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7261807469170992, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3131623090357567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05208715835872285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08798129563366397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4702715272963807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0617903538355922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37628852541008995, enabled: true}
  - id: 958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17685616491602557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7254986860924721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3908160775263563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42197871850132107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24139433312613434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0804423827964302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6048173412108265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07362191407206098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5634015959590427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0418397170111902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.342966727186764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5417761767030651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4067627595786478, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.012511292671759225, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18475383727069622, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.396349148550376, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11929410638969284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9878957544764277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.891206223753986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11353282027986089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3103961748328191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7438229072793298, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01276117513504238, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5824359046469211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0762571013408646, enabled: true}
  - id: 961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4997920879502367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5130905207937253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3303440501626176, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4254846285010123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.753746388885127, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6985117273758279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9878957544764277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2559440565635174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28993931467572454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2506961943143835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6850309381766153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5313740000131273, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2216308897127881, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11929410638969284, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2119932229593464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5359807368738541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9070517055097331, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09368832273565425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7704565368463188, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19563232416511953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1541814204309786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.042424801367282106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.007207649571749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6933966049600848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17768724780858292, enabled: true}
  - id: 964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5954621285745317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7179437352198366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0674766297565143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007505362858783449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7655668506109876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8536625765613726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3052234254584498, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2529928157828958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.114573821391869, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4642883448194117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21424448042120453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10534198498085501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.01603342531537333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7268491317568114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4165754143889778, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20202760007271722, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3294086123134052, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33610851852385115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6680898332793848, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2119932229593464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7134860081022216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.292805385767613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7575372535475897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3560709724808874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6391753326608568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9369899232502013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.00886639920780774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4702715272963807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12954771434465756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7632651512094445, enabled: true}
  - id: 967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6644223409603704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6019759979192024, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4888173361010195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8415943548727091, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9071789246685457, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5783681741559312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4982101310065226, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7671230579188463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3822502400305298, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3518646948916861, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2832129261100891, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40368983510256673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1141827996632925, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.164571074077916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8345817387667257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9605431201800297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7176814994627958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0868572611919405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2863412639052254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2540524494998001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2769263472064332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6608121068357813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15051912275841733, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4171112198363662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27461141098925634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4421170571920502, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6019448960379638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4069849893236357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5824359046469211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3757979667910754, enabled: true}
  - id: 970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48383911494350773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0653308534233163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45610335051214335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20650566706595408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3738171968483399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5289307031143828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2608138101474351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4702715272963807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17125475459547296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7913317236805343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44192134743388445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8661272549262063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6311906070347785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3124143107838377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9332711475838205, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5268558347204916, enabled: true}
  - id: 972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1849736394100656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5854951739162169, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6506258381382621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3652794312007499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4285357730152424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.611534958703831, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0080133993281741, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7457761007577135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4122659100533821, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7532136579720439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2931424645438803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37853456766168064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1290069161051577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2626825272087524, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7265465545105684, enabled: true}
  - id: 974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8635589889174158, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.655281640181145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44157413375624266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.284688312511594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7890772370345429, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.96858544143198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1834302673086554, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8784007540370287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24321793307622852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11743038954783194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6229060419328403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.922973913254147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7201167719035652, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12051831167620675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2581326959202928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4553624130622157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.444066334074144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13406219521383955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0436262498927746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45610335051214335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8456112695767606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.30726397759422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7407803131899311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2069389703547166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14057688131849216, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 976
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.02066814165657166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23369930564115937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3175211056212008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25034861138666265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5252428377916567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13512508671162243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7268491317568114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.188792378345529, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41673401860491754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7847212977369689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5359807368738541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9453711230440192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2227195847932306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4615613962841276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5723796235778423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6744786701337917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.809629641571831, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28729758851305964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0788273032083078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3497536373302712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9599400175308236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059301612271029355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0942619595789966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3662611804989775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7667133241150736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6852453656293352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7828297376040458, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1344961674156813, enabled: true}
  - id: 979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5901425087322822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17770879112620297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5376218951671878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0927514360647193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.289810211362243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17981800401568337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.412702546306671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5549573260469611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0785899939452377, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5177729979952745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3766545303417376, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38570670567082893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0904273641746642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.054275249175282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11781815890748037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27361546722275565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44718573574740694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0522289847998048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7134860081022216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31192505124207337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17053519149080154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8348936825171709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1968257189682154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3131623090357567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09131711662605269, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1151486143499887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.122865605715204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12954771434465756, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7632651512094445, enabled: true}
  - id: 982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13138531644595391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4339186768606882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2063740584776315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8959413067063042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02917830016591233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0060499509463323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2339337959381873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9350286321986905, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2597869565710424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8745370379285091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2863725813142237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6873353225388548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.935071444474509, enabled: true}
  - id: 984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7616149064592185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3175211056212008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3084572277888136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9054762148037072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4653347885015962, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.005277988833008512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7847212977369689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.341706862199763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17966696926595338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2119932229593464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5359807368738541, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21888384999797744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8494599181330247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.465947614050531, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5900106640356856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45610335051214335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6209358656116931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.916593988360223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4601603306291001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2608138101474351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
  - id: 986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.270817424971921, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14199532985188046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.249760463022205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0033094748624398207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03627994671830148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9319544881685915, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.514711351930119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7107950587631404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9541321230555284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7844538945201243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4729858414523556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9457877333502664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6715444437700344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7276117310654563, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1187624341130367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28600534267895333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8708663504623377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4169297423043652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444492390654832, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3879169368088995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1649965937126056, enabled: true}
  - id: 988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.516958866059606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4858172815038901, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.048543196966809005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9497571534867992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9826464981721845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20747923162867976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3265822410340866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4867078327527125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07362191407206098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7021434492921662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.27636192837471474, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5318737656909603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08557925573967595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7134860081022216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2633197248575703, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06943381452666925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.31192505124207337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0110181465244965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1968257189682154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36872350622785904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7465781657921371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24018159965120378, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.922973913254147, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.025615476238599, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46491170931509707, enabled: true}
  - id: 990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13533773368807658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4072513193788887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2108117177420459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9352102483838971, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0904273641746642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.891735365540506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.604519221253923, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5103108473785367, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.373621901367666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.569847396257301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8492173686712253, enabled: true}
  - id: 991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.167632550111108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7428460529956487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.001678800425733873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09030703953723007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1996138545713792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4339186768606882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6919575507723958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11638337765451556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44904870540408015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4338241284150238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6589710764346006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02917830016591233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.05255388467360311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6338581172460862, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2554189880563533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1285126703254544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.363407000320446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02298375738081959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6208656228334131, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.27579878886675396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28031289881145743, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.018086604924747562, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41423196736552453, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8855884697018789, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3166523698382582, enabled: true}
  - id: 993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7079376776509666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5491593000990247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27074727301458457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1677661141636395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4380000882180846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1968257189682154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1304754894628295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2254842375083154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3738171968483399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38053862405551514, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07198925038441176, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.009186054799691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8008348819252555, enabled: true}
  - id: 994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.45333557745154723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.243141169486785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1501710000953216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6978931542172189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17033776539158735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.089061301309515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0857103886063206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24151282934003143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2223141895694483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5175636908063159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1556520231943266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10854991049467178, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6355202925612813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08374688439785571, enabled: true}
  - id: 995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22059318788643795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44175826495354154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5694457175312644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30462436539758936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27863966722785755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2211330932852746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5144508642369895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3743688826741193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02719711815710349, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3462660649765301, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2644588115356763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1362654348728048, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0868277980253769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2119932229593464, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5661391365567603, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5106361232537997, enabled: true}
  - id: 996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9577029195462456, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7385265849114278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406129486875807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5376218951671878, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2741474660508644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24554962425159665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2147286024692643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5304508776142403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1038498004500984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7500883127400855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.05548037406399242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1411273649286993, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0954287843088393, enabled: true}
  - id: 997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.23575029172345757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8878207050901932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28209271264105135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8824867405007573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2866545760032118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1968257189682154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.282827364946188, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4556746574934818, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3738171968483399, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7415337484346791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8144536908062678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4702715272963807, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2667083628135934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7632651512094445, enabled: true}
  - id: 998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4691490781126009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7167341462420442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6523559224520514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9942257422071219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2108117177420459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.040511964519292176, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5450559283174135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5124761176924385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1850802572060797, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3975356639211681, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.406197213921737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5045877836270247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085562060283142, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1575231799539805, enabled: true}
  - id: 999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.549387655624352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0633032557323763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6078253348733067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120284138296387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31041312544090205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5160126053416699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21199195593873002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27551189598566894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44156629721696206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27469008224649616, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4209490469663373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7477193859162785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4373262451750715, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5321562655405307, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [900, 901, 902, 903, 904, 905, 906, 907, 909, 910, 911, 912, 913, 917, 918, 919, 920, 921, 922, 923, 924, 926, 927, 928, 929, 930, 931, 932, 933, 934, 935, 936, 937, 938, 939, 940, 941, 942, 944, 945, 946, 947, 948, 950, 951, 952, 953, 954, 956, 957, 958, 959, 960, 961, 962, 963, 964, 965, 966, 967, 968, 969, 970, 971, 972, 973, 975, 976, 977, 978, 980, 981, 982, 984, 985, 986, 987, 988, 989, 990, 991, 992, 993, 994, 995, 996, 997, 998, 999]
    representative:
      id: 885
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.1843921947256112, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3061693043856609, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.1094044228563957, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9238280805321897, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.250841222507152, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9730025024753113, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8013039600886692, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5800738510148068, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6502881661328637, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8193686246014467, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9345214819243568, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.05577291479365762, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.33873901455387423, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2026977998660886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7669007322355543, enabled: true}
  - id: 6
    best_fitness: 0.0071147572032368486
    last_improved: 7
    created: 7
    members: [908, 914, 915, 916, 925, 943, 955, 974, 979]
    representative:
      id: 860
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.25126643846938485, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7134860081022216, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.15508037472959335, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.44157413375624266, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7936298631239433, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5242503169790129, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.164692841100058, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6847638753943492, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0670482339402423, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6560068680847784, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.245163596633064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.014551000539364221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9456433631342671, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8905240504299822, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7250606364453406, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8693396635879609, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.12222264370753666, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.37184000728580713, enabled: true}
  - id: 7
    best_fitness: 0
    last_improved: 9
    created: 9
    members: [949]
    representative:
      id: 949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.08559213891963446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4509582362315385, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2196317635568539, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2633197248575703, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.17040873375196808, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7954926866059415, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8599588926974717, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.8719215100458584, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7113327704704762, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.907120218366292, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4041527419469537, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2964532656315733, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3782838842368972, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.04234675616292494, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.024588276369962775, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7474007134195801, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08404641498953436, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.025615476238599, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.46491170931509707, enabled: true}
  - id: 8
    best_fitness: 0
    last_improved: 9
    created: 9
    members: [983]
    representative:
      id: 983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.2597869565710424, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.1483482924134134, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8745370379285091, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2863725813142237, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.41213021434685315, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2873765193258283, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.09832567438511375, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9365428032936374, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7951378613134552, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9009062423659349, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3318381229540917, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6873353225388548, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4487308927763951, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8208761060576284, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.935071444474509, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.10050888116446305, 0.9949479510276236, 0, 77, 4, 6, 20, 0]
  - [1, 10, 0.10902635145537161, 0.9952324572320524, 0, 100, 2, 6, 20, 0]
  - [2, 9.94385301612827, 0.2906170678753554, 1.2682491167380676, 0, 281, 2, 6, 20, 0]
  - [3, 9.94385301612827, 0.2946690473121559, 1.3522016463114743, 0, 346, 1, 6, 20, 0]
  - [4, 9.94385301612827, 0.19425697167652925, 1.1085535722573525, 0, 400, 1, 6, 20, 0]
  - [5, 9.94385301612827, 0.3161702689620448, 1.45754817193655, 0, 500, 1, 6, 20, 0]
  - [6, 9.94385301612827, 0.2380841497195727, 1.1593320128911149, 0, 600, 3, 6, 20.01, 0.01]
  - [7, 9.94385301612827, 0.3075864996594696, 1.2633781061964546, 0, 700, 4, 6, 20, 0]
  - [8, 9.9836888243723, 0.3379791194012147, 1.603073937632761, 0, 898, 2, 6, 20, 0]
# checksum fnv1a64 a75e4881c797b8f2
