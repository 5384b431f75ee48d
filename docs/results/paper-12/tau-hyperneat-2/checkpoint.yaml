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

rng: 1257576549398359245 9527793850355083858 10159252908968909169 5132425208727149335 2144455042558785430 12169965883798701212 14381879763838351938 5574816671013283222 3945507240178912792 3878943418311142903 4055114574383917969 11716384128727022981 14995520726498866594 10317599229408997 10526487771483332927 1279351911012640427 457263113616746785 16241276530463648515 10467623910109700297 8103844712200645574 11014210388482667839 14210918991285916277 16018023665602273635 14506135806049698511 11826687625480356960 17740515932730133583 3142126609185219856 17620455464097867649 3851056627343006425 8671636997787189302 18272921265963913409 13237158104051195992 13584313832373719721 13072688270930394191 14742445601587224757 6670338595393000766 15697951379768163287 5955306119493898285 6644513301817615520 7020944584256502366 6091682459785384905 16393262994174038385 10497064266210545553 8110667273811692702 6033534285444230019 18024506386425698468 3176937162117918329 10276047462665563327 5596780752031716728 11327990885558157823 15096402310123418148 13105790112715676505 5836433289598636533 17154104297202997207 12299492957865452504 10354637204613209592 13481411859472305930 12758846256290728073 191197911155464520 9244663749326816459 8814295164281192600 4692446678328260520 12335799771791699720 15854643759281761636 15837225845687778679 15513707026248563508 9802433276116906639 15985058052813336902 14304652799272025298 7478780666666644928 6143871690645310763 1149091474321974546 6308920599918792614 10407529749815239721 14162642428389368383 15448982638530034550 15310493237538842973 15580382725357481770 3232282967333669956 6482606387686390058 1401127254199840364 18377842700202866068 6748768184400203817 9224336887435453851 1514718230746442564 15191045267737121059 12368322335476689138 15865737939304548801 11402712556198463046 9079526145672026497 10507194616419584895 10601825105988229863 7124512330911474309 13342450643645757990 3577966350757538913 5836191347049782272 9419336058711045686 9420386688618933307 16374247164473294357 6988488970391397212 14857745851828713691 13920069741664389752 6252806119690555441 16631294362434901172 1855995525028572557 11219804866117850278 11755640291946991354 7881926064900803428 8168138546416801836 3985026320045306167 14786071975397717819 12628601413772049399 13346901161901161123 7844656465380656851 16815833269842685711 7263372530291958081 11484121868176442039 7828590379365542126 1599228278008218553 3812176513891000681 17990656211041304847 9426922559663590294 286858893325590839 15363993174173259384 16310105698555152733 1927181404671627944 8887954156217794893 814916518157915118 16457594249501051864 9827283257503446437 6830945685536459715 13036267395817405532 17257607399085625199 6446820377719546842 13114759742289532705 7037917591469020484 13898762124433026023 5461948583988051696 13582870540768911831 3469979666159184640 5925040407481863761 4458685231745887362 16994789906308666931 2645984930783620010 1820419956802645556 17557294139354731545 8542884539151386261 17715861387568154271 9228542736489693280 12593506365233802029 5702974111282392293 6355259307063689290 9744240403635384388 7759051750191210606 11871608064280548735 16911316470464743379 14564439584511141576 12146599558043155812 5308606943394880661 10862850028849381214 7442640962323575854 17475093447397906076 1326526421714289858 17289907828856431804 1452504648526948827 9477823513274934894 9431714674000838515 9996969619192838104 3756975066919805271 13865211797740750302 14424862019178810847 18321462638184671789 9162862762133935823 17559428582958036493 18114096137537694920 9368631964135391190 2098165724291999410 11439208517320641731 12081071042523404891 1559433970811707342 9486872624847586180 14919608819671932040 3498976543928591961 9743858452906391882 9483975817074736237 17813068274786703279 8028129632216082586 4413195102138212052 10052613864844716809 12404342881792800882 11410725033843522496 5362904488697050165 16094549417072601763 17584851028055909121 18382729775414784358 1262631034433032875 17076804802673453582 4088506716708950206 7800819104681009746 17263437111608543249 9609264537018932490 5937437128084214449 9786470622410447115 16867520256974046528 1486564919991594091 4485435084666549589 4011381146316332141 9086212625336226265 14409952854892682789 755320030666004202 6400195256304597402 2603858013422203553 17723415664188858587 10477062024335177558 1404074337945201448 16951816719002297658 1253311445269648255 15337148549922701323 8729306741178441495 18199435529054987853 15760954893892258205 14528034228939634302 10622079566916610512 14044351906728000225 12589078352210693296 1064591181456621218 6405899390244185814 4009349026591486008 7867734117344179111 7423830454674652221 15643329157928204536 17704112896609725119 12275109424433148393 5924613566904297893 4210903787044733503 2796906970662311465 3189481362956648183 12473523302547389751 12403571704196446856 5428923458728131029 16415430611086836387 16900357551826558942 11810401772958018473 7384116207006718547 6892383429999853328 4882569627926447556 13553886400523570030 11344330845310229434 11482338980913239187 5021418570343656491 2531829025735948637 12500124065997623756 8927502407252295277 3680777988767678140 3759231283596566925 5822961517965147059 14900055229155963787 10899887260296534779 10195760995995137191 14597767541625434623 14844286871739280983 13615990474747500667 12435475872424466169 2155696227749522457 12967167361988760587 8311117775552260576 14105959040932044348 11712563105826284861 4911486963278274902 9463542502021790140 3259717944674991466 7960240045802013612 8142608377613502616 1236829167310432224 2933505730943472486 9888187889113887787 17773415896779580377 14742165376946920620 12014524773355316818 15484238210770143593 10503985859514772280 9404582575144478061 10347444926318370654 7356647850386941882 8696876012770096328 5372283218630145420 11501420369098187912 3733587859175694292 15502332485896288858 14821316448390106003 13950763735586136506 16924084367133207297 14263570223442013297 180185088168199974 18190980568839164516 13507722268751529317 16086996345854280367 18377453428290611160 14926730144788347985 15640781266143173188 2193489035102647401 8945267466731462108 8654074005656677108 12743268309736968363 17761966094916293954 17311286242328689335 614498987154905608 11595684007635485987 1886271425920955105 18419466615026154610 11527752434916985355 336377463313893468 205
next_genome_id: 10100
next_species_id: 145
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [2, 14, 30], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 8, 21], [10, 7, 23], [11, 8, 25], [12, 5, 27], [13, 7, 29], [14, 6, 31]]
  splits: [[0, 8, 11], [2, 6, 14], [2, 7, 13], [3, 5, 12], [3, 8, 9], [4, 7, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8708308567750378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.898409788402696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.178263465993649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4425910549600876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7845131511919029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0044359363853608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1057176351391613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25434282917680784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.613814489413339, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2094030692733827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.760648293874231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1142883617963193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7591686430922608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5011699410760333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7388201797386886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5946041380836424, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2494821014820088, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2141514941131597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8804009065567432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0977595891716245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.21298686158396607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.682821217587995, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1491320639179508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.12519805789182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18652732124025462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8436244282112608, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48008254584966825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6111993542285827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2838408179272838, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3565864725008556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7350881630732045, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17017735796458222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.253634725741264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11438704773420305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.390329600086153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2169059717046045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0044359363853608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.910731291746584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.154328278852442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5053130559099848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9597061297850993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1605263746642669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.265151601035262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40589684938539605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 14, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3742672415395458, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36549483153231505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: false}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.067609823516391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0188685531240693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6415729654576041, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.019665062996127, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
      - {innovation: 30, source: 2, target: 14, weight: 1, enabled: true}
      - {innovation: 31, source: 14, target: 6, weight: -1.2799413915001094, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5983098224230148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1596953197169424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7818362356941717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36775695596241065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11617749393212007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3728834601874447, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12728713241760437, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.488602066313527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.762881299929454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.726092880744596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0933286200638277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6436515999594233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2896986343419754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.060439561670225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26538704394207135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.910731291746584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.0267711561436554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.298376024603241, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9684630087473625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7729720594551854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5929675530358238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6945248970338236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39379353452178106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0044359363853608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2482717566051325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.910731291746584, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2454626055328502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6425893730179066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8952377823552211, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3301904304466414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0829726883058852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0044359363853608, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8996393438729904, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4435029835916375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5070132627154347, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29117156260201194, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0964378420199945, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.030283722167877225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8618614659043026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8708308567750378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3580576496350556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.726092880744596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.768471304529103, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1369357780490539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8708308567750378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4492903941691753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9685359904733106, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5483823731098799, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5586046141329051, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3897978237333328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.083016709888302, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.382937460135624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9484763084698906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1279153322435236, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.038868704460516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8774694112737281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33678968640402274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49982668228106036, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4476609642970366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8554576422085658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7817136900272641, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0741603920989857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7731713052376921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8708308567750378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5492565657448912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8249101234379974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6002044792657553, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.125828695758445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09197543197606961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.408202121709079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9412748082193306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9021224472327907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8147203750491356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05094082567300595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.815318786212183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11592118984760524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2137506605631765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8055399189215471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6930988871670913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.770486494126791, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.561788611106114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0562320132585485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.667210508282849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6650501138464939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8819491905479593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0862871111075396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8708308567750378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8484621159600299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5284692800293787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4893926202296984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07948320689046273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8497068064292957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.16263604297843, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0111028521128136, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5057222021183747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7103936611983692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.912603751360135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5840484081551922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.005074531779891367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8306989329517569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4751134165305677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6156469670350144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0672795770455532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.776668263288113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569403928601115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8806594164031336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5209535722413059, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8449909740426643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9898546494838476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4381536430468422, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35062366372891524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7408577365901299, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40658581640597014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.751753829046027, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33312789723134706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.029882404072485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6059807197160318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0612322689825024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5635458011619143, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8266515912413579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.363002821768942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1139484143373286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5294451529719186, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5709289372522258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9495006324291744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21030499931169822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5217566867854053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44573821362550525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37795840395859925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06935327156761611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.774896620146286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6711500725035127, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9495006324291744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.5664358575847617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44573821362550525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6152944727640894, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8266515912413579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5840484081551922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9626019997968506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9575664419961485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0619933506778794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9495006324291744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5848634775602277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9898546494838476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9575664419961485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19424428534912472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9495006324291744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16959896882915143, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6124288276149168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.297341739174917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08891250336548562, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3885891746809961, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12535474380449663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4862127176986393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8497068064292957, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9683461954150219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6037759719402118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.209395177764839, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36222835748909216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.100272668214946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.673951662983343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3654052985214353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36819885816484943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01368557296390871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8546817646391347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008626413480898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420020384710118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7268970115865026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5294975022512776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7817537696914116, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5120843769007578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8813911050432808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8821474157890805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06438399056525851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9575664419961485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0210863955025598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5709289372522258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008626413480898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9717765524987613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420020384710118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9627805090464545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03813550423151635, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5294975022512776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.007714127958261874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8306989329517569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4751134165305677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.301210600020172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0210863955025598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.776668263288113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8449909740426643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7268970115865026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7139885235518381, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7408577365901299, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.8534865604940505, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3654052985214353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49118180713452747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.616553113101924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0210863955025598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8546817646391347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008626413480898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420020384710118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.17735323441129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5294975022512776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8566960229435787, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.322555859528555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3654052985214353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07255458002534049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0210863955025598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8546817646391347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.581220669546249, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22986052860708267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8171696656501197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7268970115865026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23858318211961294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8325326814895403, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3798435712685432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.460487040799124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3654052985214353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07255458002534049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0210863955025598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6076771288544707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33105052841798877, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4707246125211237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.008699419900942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.055832669821061, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5294975022512776, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1504632261480916, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5543276421221158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9903853476399522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6142683793915229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9575664419961485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5709289372522258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569403928601115, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8806594164031336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6333972494943392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2180313657979217, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35062366372891524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5840484081551922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4707300702386322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.545451644680433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8965139303994647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2235870888020537, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4696448775514417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9495006324291744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5470626610358242, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8449909740426643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.446313444066454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7268970115865026, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1472349907536905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35062366372891524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7408577365901299, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10776019709773998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8306989329517569, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4751134165305677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9933369332418561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8546817646391347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.848135705769945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0362282706334247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1632489125387181, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5905566572198604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420020384710118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.701464392206088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5813940982365342, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35062366372891524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43266626842663536, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9722143896133311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5675634565771107, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.33682788499689914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.980685847887721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.099711044750605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8806594164031336, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8449909740426643, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.698041749610671, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35062366372891524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7408577365901299, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3099405813323438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.811182471143001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5590235243381925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.673951662983343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3654052985214353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.296984131847609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5419608352419423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.901435142004031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.935486657993808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5490058433891372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10197757448857597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4638487198630665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.572373336645125, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -5.13591220388027, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22037681003292475, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.418844737648967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.767831456860527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.051339255678910733, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7144778650612065, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.771695131964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18525652731477238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8796180290668502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.673951662983343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.083259321428193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07255458002534049, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0651547612304957, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8546817646391347, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008626413480898, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.613028114981466, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41651410819980106, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5420020384710118, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.1559167549242924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34675724881112335, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4966829212848554, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9094238417320935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30896616319833203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.366931988502497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.763299004653148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9575664419961485, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1498052002483805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5709289372522258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6451055357341975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9821520214821844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.44573821362550525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0014223659967139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46759954135646353, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05199853736457438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7747040262883904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5502731657776946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06003008117415631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08249448655019057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8297226892427618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13471457600899936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7943265165619876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4906294896661237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8156184936568158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3428396074568076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4512477087391511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06003008117415631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.3790633138621375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1934648584378085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8514558071103029, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5896333699349638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.851613833608437, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307332919109548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.570265573553303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.289082057851441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5502731657776946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9148798304485035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10031170155254676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6007200476973997, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10187950995338865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7145428063334147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2941540104585325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4091413646127706, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23885846841704433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3428396074568076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7649331928223266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8231045328013432, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.720745353891765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.716015147057933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7939547066993347, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7199037311813462, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.851613833608437, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05199853736457438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.317108617619957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2825774083843622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.618066363432554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4661031476005917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5784630406916489, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3428334318258601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06003008117415631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.337491908932785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.180278708241079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9180114558206642, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10241375027265087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8920150479858073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4926645590788225, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35417233539555965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2628650258976797, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10031170155254676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.390141039894995, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4923397839219046, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3180145384789204, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307332919109548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1791319729554433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2884421976739159, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8681820476213913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.005794145904362447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.002674371111763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35417233539555965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0085795444299537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06003008117415631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1934648584378085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.281123360738891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7104266613819912, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.851613833608437, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9036688112536868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.189086217187573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.282753582583037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2584137513464166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4398715851379191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6600592020242247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3336380001922343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2510134141050138, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6527413221401062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06003008117415631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307332919109548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.317108617619957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06642366380587283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9284403782601807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5409056024845978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.767501786627978, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10031170155254676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0911507813196173, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1015197779056005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05199853736457438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0395786795750066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13471457600899936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9832324985186551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7787727050785049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.373210731123665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4359869517348098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2762069607765232, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6491671029524455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8994563325376924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.851613833608437, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2182747689510308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8338949913861935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2273841697983845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6773770060481886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5502731657776946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25412564950748195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2255681357753718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4359869517348098, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3209356815447675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4965966265049242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1858721533109433, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6307332919109548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03249898233619308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.317108617619957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.348080295707768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8341447249745415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.5172452206844116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01718356348479999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10031170155254676, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1934648584378085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06969271490943063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9774757002981747, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3953868210535494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22984698961944305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6317352729587999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757410538492517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9118523130899843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.588315708713671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1233636969410739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4812235523681974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8097676941293126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22984698961944305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6959542046873044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9455582516999812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0593253662472994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9118523130899843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.588315708713671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0911829935615478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1813045831884856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5171201464626921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8097676941293126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21982814667440373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3559486492125816, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48760928217409827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9117378650774302, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.003288858515142379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2311750091761766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.230728311961793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.890257907583662, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.645587619266186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29970244170175636, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24936841525944983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5548600048318983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9294889772224537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5464866228728282, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8873477058132726, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5788971118525582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1238838446565995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6317352729587999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0593253662472994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9734754766836227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.720333099588039, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0977723261927015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13855002172786327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1813045831884856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21982814667440373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6387502159467728, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8394214875698633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7167074609017912, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1453280452662888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24843736115040083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.472160750401619, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5954378342242697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44128519524649745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1233636969410739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4812235523681974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.242488530911941, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1236219079988397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.759081846634434, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48760928217409827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.500495087124861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.010893597903344631, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2311750091761766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2038608799125843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.508752775839013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4741622086396795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.588315708713671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.263157807059175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4812235523681974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31357309456544147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34466246731604944, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3953868210535494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22984698961944305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3198548866387799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0593253662472994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9297531111717914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.588315708713671, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0977723261927015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1573217042243173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7502717177218905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.008238360847211221, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8097676941293126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3953868210535494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22984698961944305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05144648820445008, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9601029998289482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.757410538492517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9297531111717914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9541521998342135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21873429841284783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3575003734878774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.897416228083872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8097676941293126, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21982814667440373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5788971118525582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5975372393020073, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07198480599307822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.229910624588929, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9297531111717914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.145078090143565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0566745071435524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0977723261927015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7121995455257597, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6539298354744922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1813045831884856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09728401217196007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21982814667440373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5585569467463467, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4305244607151146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5788971118525582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6317352729587999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0593253662472994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.090592941265508, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9541521998342135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6905060218248296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0977723261927015, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21873429841284783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1813045831884856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21982814667440373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3953868210535494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48760928217409827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.003288858515142379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6317352729587999, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2038608799125843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6922345165494512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2516757094625302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21873429841284783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4812235523681974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.638940773821925, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4827050093298024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8483332796469674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5788971118525582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.003288858515142379, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8393588644489157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4660392950282137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9297531111717914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9434758430943281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21873429841284783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3788534848001652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3884944674855497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7649350238388808, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6217224789024725, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3723040158785193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.010808701203577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2742442489499108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48878690421301296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21043827135498283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147473111748773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4345225224219598, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35648707091406484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.644587558073434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.293374427221544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0778150423974018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21043827135498283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5474897973913448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2721400369305473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3716305263148905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.013163411664536717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7198900689694587, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3320920288245852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.317806348676989, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3723040158785193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.010808701203577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6545366595211821, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.55253616875651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21043827135498283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0205263294049904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.197614437218728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.506503389728816, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147473111748773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5162775586439285, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26726675995773935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7779664294050215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8516148245554456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5310532097853917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15253374039262932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1237417165581647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9043665093883415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05612425286819578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2721400369305473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08916207988071412, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4979908118736849, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2839190133529808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.293540473922943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3320920288245852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7541954478074191, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3723040158785193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7713023639297871, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9562569917971415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48878690421301296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15253374039262932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2721400369305473, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.335973366486906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147473111748773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.693074879117419, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7541954478074191, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24558771824687814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2742442489499108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0778150423974018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5310532097853917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15253374039262932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2588519889297423, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23758222891009784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9638059643326887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.419410098780141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147473111748773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6806547984448302, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.006782365976015559, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.010808701203577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2742442489499108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5205552156977062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0531472465982015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21043827135498283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46564908316122977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03398642217549597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5147473111748773, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7076482855176656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4345225224219598, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3723040158785193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3028049807123616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1584986667971442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15253374039262932, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9043665093883415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36492721015596086, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9639128738454321, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4979908118736849, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2839190133529808, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3320920288245852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7541954478074191, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22749601936789482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.010808701203577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2093765030838581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.52382660124186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21043827135498283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8072850341386175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9659454059165078, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33888288769676933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3672615304784792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2524689011602956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.4345225224219598, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3723040158785193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.010808701203577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2742442489499108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4851106300690727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6157087178768936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1708768583680385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.034167557874210774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7018297812239835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.402511158002899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2991886077967927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6929155977976943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6450199415366025, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5831126075530941, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0006636327284388, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.687766223751506, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191196493944213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28937240431282363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.109524749010981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3354536982088686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8821339396420887, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6600328269151797, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31079850846205836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191196493944213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36769725773270784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8970295207238168, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2670613373503947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8599365790757705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17824312994648014, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5308842176276913, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11082740701457872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9172349573141039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7006268901914587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48579454682178536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32750436833093965, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20853186310237481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7796958895728866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8730897773065651, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07578019654485302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4416415186732318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2284949921881736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05593236048302408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5355846882910826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9770926244743757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1485690545686156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2821254211314486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4808078615023852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2119928677036937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.198083576520116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5652857105303999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48579454682178536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8591304905863976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20853186310237481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9255271127178439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33363964573841715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4422947997584268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4878538922101946, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2284949921881736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9468965200096882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1730039037708868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18097144865738354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.335573988144149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19125918403638809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9255271127178439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45798083044194876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6721556584882157, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.01731993752630956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3440824632816872, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2916419508810397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.476553903254958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8989746737448953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33363964573841715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06585706766700367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.220357521744503, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.366909333732718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.959095646470663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38872588355066484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4183009386774912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.33107503636868457, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1910110133017022, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.542834286708475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2119928677036937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1730039037708868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7006268901914587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48579454682178536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20853186310237481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9255271127178439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33363964573841715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4183009386774912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7804111431055456, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2284949921881736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40494661076512617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.185425376397242, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6610111301450663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.619119934287376, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1863631893979214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04573703873203416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7099414466974026, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0928757549771735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2612437632071354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.21604240423367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1730039037708868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23638407262351138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3598158995344645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48579454682178536, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20853186310237481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9255271127178439, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7136235968702389, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4183009386774912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47127808559380874, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5834389809480385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45758704466947075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.580953977219617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5013253784246897, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9968128448406597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4283894154021838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0568623684308482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.184843635735687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3336805558644302, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191196493944213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.42518437164367, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32365012471492927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3216947061144641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191196493944213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4679274121223687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.031214352971541917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5183843089395275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.078739958057493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15043708771354258, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4429625375719414, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6513891447130955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0208943129680874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.38481888726298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25172727484398977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05338006350506025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.332592885629421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.175743032930209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6737812755787841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8712795033902827, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3191196493944213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4377744235359809, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39670892711812544, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7425408881628004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5419141242637293, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.529452452393543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3487181757059714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20853186310237481, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18724585129365734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0138806141760206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7356434255484254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13513526362796036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31486742757333475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40810053023265414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8839410436121102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2299368849393454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8513539343674881, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3640315533676692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7357832457421744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.496428887378488, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.098052390440395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8921611828813149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07344361780618255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07097033091992022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.323872911305103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39510268130916193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2967392796625445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6926447574651056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5295583205037712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.098052390440395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8867107417806905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.090107528021027, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26005715453610256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8880134376518494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2163174103287199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8087919752136646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.323872911305103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6926447574651056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34788494841348255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0480116292318602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8921611828813149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6958609443894397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10854370478430675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2163174103287199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12971000791127751, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5361301650368739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.323872911305103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21644103309410612, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.386620923576678, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23402685298062698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.098052390440395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8921611828813149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.610680033980836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2163174103287199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6526158125106721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.323872911305103, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.750542890236854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6926447574651056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2545515515038814, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.098052390440395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8921611828813149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8722137056334069, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2204052232343463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07097033091992022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0417077984458776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.170463469089936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08125728479338729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6926447574651056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.902577093026145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8921611828813149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1011827637129885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.191466299951228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2163174103287199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07097033091992022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.692173990352837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4860934589194703, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.098052390440395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6743777727887479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7923303564730569, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2826351503031823, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2163174103287199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2232372908668454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5780069656868364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -4.336950912446082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37362406812792925, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9127352248446274, enabled: true}
species:
  - id: 98
    best_fitness: 10
    last_improved: 88
    created: 65
    members: [10000, 10002, 10003, 10006, 10007, 10008, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -5.5025203193649865, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8007444435107682, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4935395019454698, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.61190152391698, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6598584982768259, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.469168938276441, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.464021539570287, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0122826076741545, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.35350377585632387, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.445207731499844, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8266438689201416, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.02023812813777881, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7032594751172262, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3950736587071635, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.968567259439945, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.16558083136139895, enabled: true}
  - id: 106
    best_fitness: 10
    last_improved: 79
    created: 75
    members: [10019, 10020, 10021, 10026, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7122758975596811, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5058732949496865, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.4888918255415719, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 5.0968256650656, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8306989329517569, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.0098344343023498, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9933369332418561, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.822200907327025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.963108313923269, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0618021604020362, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3620510501585663, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.06398236306285665, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4859258286749832, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.123424326344452, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8653819638390985, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2124575620112643, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.21666421212575004, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.4186760875340243, enabled: true}
  - id: 117
    best_fitness: 8.375803246125079
    last_improved: 87
    created: 81
    members: [10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.05199853736457438, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8710697510288176, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.317108617619957, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.157623589782071, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.569973766161816, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.519123177702952, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5502731657776946, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.6289545015161875, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.7676720015581373, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22750847676527544, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2255681357753718, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.4359869517348098, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5559629405417137, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.988669766043372, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4965966265049242, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.1858721533109433, enabled: true}
  - id: 119
    best_fitness: 8.32894891315426
    last_improved: 85
    created: 82
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07396433638167554, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3203543285772295, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.634590342845487, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7024668834399218, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6317352729587999, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0593253662472994, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7789590520056362, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.117397932528355, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.588315708713671, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0736651476743706, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5481701668146721, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6930312298573228, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.21873429841284783, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8657422942850018, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4211667926787912, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2836223647080092, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.033022669412751005, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.41367364022392134, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.09123056305709223, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3884995402439162, enabled: true}
  - id: 129
    best_fitness: 6.98412161498365
    last_improved: 91
    created: 89
    members: [10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.24558771824687814, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6239494971159636, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1615876378392818, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.39546366655846, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4363460951156681, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.550529293080459, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5310532097853917, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15253374039262932, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6221655903657464, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9043665093883415, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1348798727967964, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6692229687071174, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3583666503614461, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.08916207988071412, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4979908118736849, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.49761108663186815, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.460025999594853, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.3320920288245852, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.16243909500321174, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7541954478074191, enabled: true}
  - id: 134
    best_fitness: 9.966631379641846
    last_improved: 97
    created: 94
    members: [10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092]
    representative:
      id: 9976
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2525495770420989, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3907920734961055, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9843002410757669, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2119928677036937, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9987793777131166, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.00865913479565783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7006268901914587, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.48579454682178536, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.20489309550055668, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.4985269799257956, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7392903284709225, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9947670659802392, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.019729007437601, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.33363964573841715, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4183009386774912, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6697414010283241, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.621892427786163, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.31309676623474414, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.27764558642480996, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7225497130937493, enabled: true}
  - id: 141
    best_fitness: 4.053092269541428
    last_improved: 98
    created: 98
    members: [10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5546712344331932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.9001263609633186, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7747040262883904, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3244253720212905, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.2067091545438124, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2334501239682685, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6075341190649257, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7483226938502112, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.45578865683985076, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6073978539644114, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.805285262147597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9222173816017116, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5484702734090257, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.22352245505905086, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6987856889114814, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -4.323872911305103, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1934648584378085, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.5401984565325004, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9640727785648273, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.610038582869688, enabled: true}
  - id: 143
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10001, 10004, 10005, 10009]
    representative:
      id: 10001
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.898409788402696, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.178263465993649, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9893943238555563, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7729720594551854, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7537616740279699, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4425910549600876, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7845131511919029, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2799413915001094, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1099628253785696, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1076639686365297, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11896685992432404, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0044359363853608, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1057176351391613, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7537011233951084, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.25434282917680784, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.22852792235243502, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0354578232274314, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5559118653607307, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.613814489413339, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.600827837129199, enabled: true}
  - id: 144
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10022, 10023, 10024, 10025, 10027, 10041]
    representative:
      id: 10022
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5248059240550715, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.40658581640597014, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.415393753947195, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17207549238125752, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.751753829046027, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -4.770058471762638, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5553926299755042, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.2369943072890512, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.33312789723134706, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.029882404072485, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4649102398167724, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6059807197160318, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0612322689825024, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.1136295463612284, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.07900943849199876, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.040103959090264, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.772931889025932, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.38562273364815025, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6292334214191251, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5635458011619143, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 504
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13690358650147966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024303714915285712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1893073664177582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24832858971814117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9957029887092984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3087699070990779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7608004835220719, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7609371921542466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17121062602721265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22390945092226594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.684413552443418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8561857467625219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46815721029193164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8497736971449981, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11011360787362065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35935014058800197, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5120713002689333, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5089739935068005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4905112720954397, enabled: true}
history:
  - [0, 4.380293030791585, 0.06075749733430352, 0.46556838616584467, 0, 67, 5, 6, 20, 0]
  - [1, 8.990235977531974, 0.1890240538972095, 1.0395104099106236, 0, 181, 7, 6, 20, 0]
  - [2, 8.990235977531974, 0.1749422781731888, 1.0212710821862887, 0, 200, 5, 6, 20, 0]
  - [3, 8.990235977531974, 0.19942762302625602, 1.0000639065008141, 0, 300, 6, 6, 20, 0]
  - [4, 8.990235977531974, 0.8065430110287306, 1.6727893488499161, 0, 400, 4, 6, 20, 0]
  - [5, 10, 1.3955190722661535, 2.6670175215753624, 0, 504, 5, 6, 20, 0]
  - [6, 10, 1.3724769266428518, 2.611536479086185, 0, 634, 4, 6, 20, 0]
  - [7, 10, 1.3859019655780564, 2.4877767257625245, 0, 712, 4, 6, 20, 0]
  - [8, 10, 1.4310277358845016, 2.686250435922302, 0, 819, 4, 6, 20, 0]
  - [9, 10, 1.4872589059832442, 2.6556529704450407, 0, 910, 5, 6, 20, 0]
  - [10, 10, 1.3268850761640452, 2.4638043100349285, 0, 1011, 6, 6, 20, 0]
  - [11, 10, 1.3886730253151525, 2.619274386621262, 0, 1113, 7, 6, 20.01, 0.01]
  - [12, 10, 1.44534181069149, 2.5722663971072746, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.6264765285785308, 2.6341250633115756, 0, 1314, 4, 6, 20, 0]
  - [14, 10, 1.1211721391701277, 2.3330965785668196, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.0845897636160013, 2.267829625598608, 0, 1500, 5, 6, 20.01, 0.01]
  - [16, 10, 1.3318001436017344, 2.668715660820677, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 1.2659738313892621, 2.396483927431621, 0, 1700, 9, 6, 20.01, 0.01]
  - [18, 10, 1.9334884995618102, 2.991852972948387, 0, 1800, 8, 6, 20, 0]
  - [19, 10, 1.8212373028485411, 3.0494069077242307, 0, 1900, 6, 6, 20, 0]
  - [20, 10, 1.221718449640516, 2.665205398617498, 0, 2000, 7, 6, 20, 0]
  - [21, 10, 1.7074622350085285, 2.9850878842089257, 0, 2100, 5, 6, 20.01, 0.01]
  - [22, 10, 1.6748574486904115, 2.77814889775115, 0, 2200, 4, 6, 20, 0]
  - [23, 10, 1.3557095698602097, 2.450456856393242, 0, 2300, 5, 6, 20, 0]
  - [24, 10, 1.4642305903850845, 2.4882371274717743, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 1.7375583822354224, 2.6457788488027196, 0, 2500, 6, 6, 20, 0]
  - [26, 10, 1.287052914805051, 2.3551974349625215, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 1.2270717318056987, 2.4051487213496165, 0, 2700, 7, 6, 20.01, 0.01]
  - [28, 10, 1.575327197184493, 2.5621597262194316, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 1.6583791608165408, 2.4840974472615667, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.6063759336964862, 2.469539224143711, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 1.5539192314980559, 2.649851113765299, 0, 3100, 7, 6, 20, 0]
  - [32, 10, 1.744507974464151, 2.818619521761211, 0, 3200, 9, 6, 20, 0]
  - [33, 10, 1.8443851106735554, 2.847473258565741, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.9600939756926041, 2.5945029503529002, 0, 3400, 11, 6, 20, 0]
  - [35, 10, 2.823610690586903, 3.48701888910907, 0, 3504, 10, 6, 20, 0]
  - [36, 10, 2.2058367966284886, 3.204988755776, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 2.044090095715401, 3.0435055433849874, 0, 3700, 10, 6, 20, 0]
  - [38, 10, 2.1974514917408845, 2.8737109641719787, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.9211356638751338, 3.097811747451009, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.6064037768330288, 2.5215883586668686, 0, 4000, 9, 6, 20, 0]
  - [41, 10, 1.558816104791873, 2.496904128806752, 0, 4100, 8, 6, 20, 0]
  - [42, 10, 1.915218674259747, 2.944094690380591, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 1.891141643393925, 2.8851999037622793, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.7988066193073282, 2.6830072504291076, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 2.0846935473467614, 2.988010016333884, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 2.0055084090061257, 3.0623304751950653, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 2.292903027446683, 2.7814656968964315, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.4927515733158927, 3.349368741586976, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 2.2751381244832753, 3.245992486204459, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 2.4222892476994358, 3.1570613711253337, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 2.343044147762932, 2.92706947486926, 0, 5100, 9, 6, 20, 0]
  - [52, 10, 2.6199242906263063, 3.4097310218242454, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 2.4887998510202136, 3.2363326993031754, 0, 5300, 11, 6, 20, 0]
  - [54, 10, 1.6740917513352387, 2.867183804144236, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.6652908808941413, 3.228175886167094, 0, 5500, 13, 6, 20, 0]
  - [56, 10, 2.6149649928158367, 3.311723283086149, 0, 5600, 13, 6, 20, 0]
  - [57, 10, 2.143859122450774, 3.0835116328243717, 0, 5714, 11, 6, 20, 0]
  - [58, 10, 2.5478438130739307, 3.17632026093753, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.801538124765004, 3.343382184617259, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 2.1513029229699185, 2.9462794900687888, 0, 6000, 12, 6, 20, 0]
  - [61, 10, 2.3101201645326426, 2.9233519709274547, 0, 6100, 12, 6, 20, 0]
  - [62, 10, 2.587075752760013, 3.309320237386052, 0, 6200, 11, 6, 20, 0]
  - [63, 10, 2.4268635192279433, 3.147683785418235, 0, 6300, 11, 6, 20, 0]
  - [64, 10, 2.7154034309491575, 3.1743833571615006, 0, 6400, 12, 6, 20, 0]
  - [65, 10, 2.7898693782283273, 3.1792391010548866, 0, 6509, 11, 6, 20, 0]
  - [66, 10, 2.173522519061969, 2.9460780648410516, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 2.896187564349117, 3.1632412294079995, 0, 6700, 10, 6, 20, 0]
  - [68, 10, 2.515810495577588, 3.0431050150671237, 0, 6800, 10, 6, 20, 0]
  - [69, 10, 2.270091426621729, 2.9651510963269976, 0, 6900, 9, 6, 20, 0]
  - [70, 10, 2.370750673848185, 2.985858274526667, 0, 7000, 9, 6, 20, 0]
  - [71, 10, 2.207887423615817, 2.7071946281201225, 0, 7100, 11, 6, 20, 0]
  - [72, 10, 2.3690664247189406, 2.9964715433806846, 0, 7200, 8, 6, 20, 0]
  - [73, 10, 1.64828203806214, 2.5660502064822777, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.9243823526755621, 2.5822262397839997, 0, 7400, 9, 6, 20, 0]
  - [75, 10, 2.0534994376451903, 2.893638761299723, 0, 7500, 11, 6, 20, 0]
  - [76, 10, 2.178012826671972, 2.74024665167978, 0, 7614, 10, 6, 20, 0]
  - [77, 10, 1.6373709298304826, 2.513635035803499, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 2.0905633030642865, 2.687291397284223, 0, 7800, 7, 6, 20, 0]
  - [79, 10, 1.551094657289363, 2.6100499708571037, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.8497725688794204, 2.785069027938088, 0, 8000, 11, 6, 20, 0]
  - [81, 10, 2.0633343088000746, 2.9641202518386405, 0, 8100, 11, 6, 20, 0]
  - [82, 10, 2.199636357598296, 3.03418417442231, 0, 8200, 11, 6, 20, 0]
  - [83, 10, 1.882142512235127, 2.9849892212021127, 0, 8300, 11, 6, 20, 0]
  - [84, 10, 1.9152609004215713, 2.932821593260041, 0, 8400, 11, 6, 20, 0]
  - [85, 10, 2.4346279468799827, 3.1129598523511315, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 1.9696025675402877, 2.9108699041872463, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 2.5664290272759986, 3.2606688268258965, 0, 8700, 9, 6, 20.01, 0.01]
  - [88, 10, 2.2387709843399115, 3.1765582139845048, 0, 8822, 9, 6, 20, 0]
  - [89, 10, 2.3688320743443327, 3.210620602077046, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 2.175941786824152, 3.0765551164457396, 0, 9018, 9, 6, 20, 0]
  - [91, 10, 2.0670882282868246, 2.93144379981114, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 2.1657405699431806, 2.829036628486077, 0, 9208, 7, 6, 20, 0]
  - [93, 10, 2.1074924315168144, 2.989208839613016, 0, 9320, 9, 6, 20, 0]
  - [94, 10, 2.2979306974748663, 2.899597940383148, 0, 9410, 9, 6, 20, 0]
  - [95, 10, 2.2033911357984852, 2.99793694100537, 0, 9511, 9, 6, 20, 0]
  - [96, 10, 2.168555805888561, 2.9563535133571732, 0, 9608, 11, 6, 20, 0]
  - [97, 10, 2.001156077952637, 2.7271964123287353, 0, 9716, 9, 6, 20, 0]
  - [98, 10, 2.2811162986824525, 3.012335727157644, 0, 9809, 10, 6, 20, 0]
  - [99, 10, 2.5380568556131133, 2.838721231567785, 0, 9910, 8, 6, 20, 0]
# checksum f875951d813864db
