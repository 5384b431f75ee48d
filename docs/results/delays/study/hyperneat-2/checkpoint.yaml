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

rng: 15321936394084801607 7077182315074218886 12755903844371813689 933975360942824170 9903387482644379208 9815343585829637199 17071512120367139256 11214355248347419513 17625654599566938891 2718349769579249040 15830200941411710612 14386367890054465954 12645958004276857498 3623382086048512200 14798061669532484855 9283492943120984519 7860935051130789858 8821255045439028821 12281843496259041183 18266539954857611071 13221069971609565432 933139021126589735 3792004248595506235 16614678737951598884 8690661894339325333 12040150965752493847 13504732388603439105 15048491393294897972 10656806168583031212 4348184978727185969 7904406462774762947 8931696016144045538 17854098540459803591 15572736538010473564 15331203788943915962 3890829030202601253 1239243748299267635 8489828131321492562 6639376092503343554 15556739378664156538 8560145290144879342 7887813330040047972 1420515425579771750 177897618722857334 12415832367995251777 832268865444217793 16454305174002908246 12698493929222740409 5896119242614955127 6144255748906274591 8953979245232524617 432058516564095951 12662750021043115818 8576245255638401327 10824986692568967569 12412605899741007678 6101256245671212268 7004506143042884336 5626233920784821465 7515734279085819547 2613408321459233684 14306780708253197731 1006306478272321340 17553175317027876433 3721153666431101887 1297543059416691392 15964920393350938354 8219914672929918076 2648525096911566431 16708210932585808313 14154048058148450017 904609853977889582 2850402536411501764 10495016256765089637 4776629790067221415 6699723522518374466 1689651138955563853 14766986013289439474 5231615320289415504 5481556177804602971 14086326260651525040 4065809113395522177 10343917785761743739 6538101158689570679 7880481427270287542 3733220768779833665 18085228557760840243 11943779907283318854 2058034800272013551 17952926231522668998 8146217188938634714 13276948422841771328 1702330176105028268 9075327275148537450 7114523206788496783 11816987335288470946 15651577947373258509 16707146002593947273 16813796997796366663 9671561219987802998 11950611601413198922 17292778135928486416 8950451711435334805 10990756516046867439 3085546457266580876 14935554451518621003 11316065464518429248 464493733044710436 12074132033588470627 8568546441916296677 8956981729026482667 12525579232382135102 13284816786957792056 6911660814240008425 16074108429744443479 5688306709866471594 8541159130184810894 13388360504781491432 7813998626012199560 15295329215641084073 14602847447515877978 3276167970654870858 6958009310329514171 17900765188419915762 18001510540442247476 17120786200820070186 2546616989645872748 2566600972337795464 1443639175976465222 16285440301446097180 7951690646727086252 3560966058169549371 697974991216002923 1008231919297207575 10892591187390073467 5648017070365333256 16944537787521264749 16311454541094403000 5464526165628496072 16285494800210852038 16939276769854771523 1895780358786349122 11027409719953681864 6957490929881953825 11052287551740336867 14114963665626331937 12274804199460278168 9882432795620729803 5365640131496014360 544781464607582150 13615925623658905409 14553715425850636258 10129473592576482146 11316568975532284091 5559121472418974022 11445187898877568416 15533398118206722514 16850418005526901296 3132223721047183591 8091463085029341663 13566905387447926783 9206962541017962066 3130207267521517001 4642497165684764272 14919514419466531704 1402957455092488848 10457692126966651828 5145058544326557289 11544265153487106662 14015595919366344271 3357548388888642031 6035994265182569482 9452657326478971011 5762705390695105998 13224319731833902899 14723461577986263501 11339618844164289395 5395552295527453504 4694149090524454241 9533299857503214204 10053333019799991354 10934470267773856730 1874878330395751533 6115657563217388219 441444265124454947 14037745110031595427 4461974664246049690 110969159913461356 2939727932169076767 16707905824667332705 4908032576905314030 2105370855993391267 17440009009743352350 14538826158801465608 16813469556593690204 13377203127148910634 8392561405297811788 1287918076556979184 8809185083732937383 7300174723446601773 13928184398232291342 16317652776619515710 511167317283188891 17882104217130193009 2536124173082201217 5300039196934668526 16441182521158731953 2778006913066816419 11512552983778301101 11852381228804648013 4428496296127588247 16652423270471133328 1052040266942697463 17930775949788007608 452702080916474573 17873048610555645883 11791499329304527715 14692218351503955728 9581677506299272549 2921947082740330581 5971253950700970663 17039766872053021280 83179293344909443 12236387372892462281 14763616440322502647 14773165051295407914 14394180520310774490 10011594107826151015 13795334607212278758 2731862645734170629 1974966249313543010 10795070573775174191 10199437007330893235 4017096906067844011 3203652154873989998 13132581680303261988 3718175694365728904 2073154799614709975 9577132495011296770 16974482707764071176 12192637442461886765 10577906105642626302 2734223680600716750 13408332781369761482 14180814442671099957 2759199698719759383 11596171671880458377 11007659854349891906 3416669653822607257 1867780161271956834 3331979278505931563 2010027501013207073 11235798106062313033 15437055064563213353 6662219074778343035 9587821939374045123 6284400622434156619 13409226649952237060 18119539863498298959 18087293100396087342 14749220289187357986 10890240107851252304 6324955214447845588 9189967045584436332 4389273070352239033 7923824716179676812 2852988351958928751 10351359070887096413 8939217849743654204 10895714589714754067 11092807758528423499 9526855365134837682 10290429270039143540 9786745465349676295 12506798684414931606 7470345767896201994 18331455783653766053 3124241726845387727 16498433363149267813 131545358494801715 456995975708368503 10425989325947980231 3117365447285318287 12252180130157547550 2536166533268839976 14368535772986796144 15501758634435176358 7199905254452337336 4474049619648535355 13336737099478315192 11159113912691708486 6225113735396046965 13404259647508873012 17424842519620446353 7407551000488501910 11920108987239514415 8504504985231714811 15227234561154958470 16558130879089824042 5939471943984018477 13523137412459103998 3143456420555035764 6815476039746189467 1040015530107254115 8276953838192499071 2807524790980410622 1425853840342610324 7306745107787962666 18443049480269648365 14311292793423307470 12524656734779881833 5084172028120044138 218
next_genome_id: 10100
next_species_id: 27
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 6, 19]]
  splits: [[0, 6, 8], [1, 5, 10], [2, 5, 7], [2, 6, 9], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6788564900398031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043199769779589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6660711642702674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2082796569425368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2009507933087895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1443799848451272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4402882473105585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8218125780958203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4506144725223393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12883236956440586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.627516804673449, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7874290512994587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043199769779589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18288491489170838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241392387855259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2246851908128114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11384408184872541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2009507933087895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5295406751177334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2202944721737272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9026921592670931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4456976331685995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2852445252490483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43794557495234687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118524094278638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7566335376972138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5079508960330689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2510320782396924, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11106600053567367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10050221427229289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7311562769313391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2924554617839772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3776684106721509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9627578803826355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7233016289427078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7543826874517898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.276728752225463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2728647514072913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5419311606224886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4714453818862858, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02380767337438927, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2926287051454034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2840639916953014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21173767168193303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8976353713038934, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9917746345297402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.684322796143961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9164819838100313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6708219839365059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7148313314820898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5370141452506476, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40886054879978523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2978167940693963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17274738500010173, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.18855632442996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.376897947983853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5735221399091563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23450559530812765, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8304972011432247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6290431211669467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.356088019652678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43794557495234687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8165689625320716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2772936229028151, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5254638819889064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42546101709075934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9585693108431745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42449777733677657, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0137200840420535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6758947630874487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06252110465478894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8778376933651777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6791821288132838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8546222006842814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.034979317069221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8869821504962051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8763477788657394, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1796474736000788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4281881164979586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2924554617839772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7015453139108028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2961651922789088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4977644709857438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8838472067299841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4842324939438214, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6594163042569434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13240181420355768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.656684032633147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8049295352322635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5689104024323917, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2814780016905202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.055371744970688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3944903726768259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12381297304764749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635639719462191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2288901330562831, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.82134806440002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9073642389670595, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7019172115096374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5037719902067306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7874290512994587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4173296251587624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20121818287777238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.353751786742411, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6776431742978428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9283403438930626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5967081906965697, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1703798590743768, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4979564447782705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491251552844736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6338337201388908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8105999236231911, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2415795326381993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0421982342580027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005058896837397742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4921829711072729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49348705823606265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.746678802478193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0056186076291769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9401966031933694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810982761854772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8614610291227025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7864638059536277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.420143645513602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8468803550132542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5613157704361205, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3003278328926029, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8469931712329852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7877397044640062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0501627370131437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4574890744071436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8297253669206164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118524094278638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322696665697638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2728647514072913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04339627676886293, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2113234324978168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7247553811951024, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.457277715503501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5419311606224886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2336892328552094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4529418491882523, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9599024467769247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9356370466191806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06442334706426522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9235859381258307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38192626877909946, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4173296251587624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10730021812657808, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7403794221381228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3225656535786712, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5607087980106655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.36214328801761053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.456584152746316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06326446744902414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.748396813322934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4173296251587624, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3816135638397897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9016672921414097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8468803550132542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7233016289427078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1375812641029313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16511568193759285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1380804272565891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2998328592294683, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.197020534404363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.017449784555431613, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13009763164164234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8570289660496283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7981284416885936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3321511293313232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6788564900398031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1331180879692273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09588538796657264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5419311606224886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7359494009783765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1600924213351964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23996527954988156, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004719359971142201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1244142040062362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2924554617839772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6282342097685559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2565140102663347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3386431183133783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.631807348475265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5024100905799092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05765926098696761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9341039530169519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8099683863385154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5698719282115696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2009507933087895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08238078837216012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118524094278638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7150664980176662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02121808116596824, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1274116444104272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8295202167679379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9360553507728486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5997029107958727, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6034895307122691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23127940173246525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.746047040138287, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17841897295721032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12397834022715104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23127940173246525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7716828998081907, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03305499378396515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5206115017542823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2924554617839772, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6282342097685559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024334543584964008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633875129982266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.557446529956069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.746678802478193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8653420601879545, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238430350580386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6419603587353155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05763819231813139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.452839302028003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2834378145731623, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8838472067299841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5784297184816392, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4688559367511733, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7233016289427078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6118524094278638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9307131953111264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2728647514072913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1380804272565891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0416868619037882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3912013710124963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0316773939885362, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2651204024983866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633875129982266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7626679928161806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06457100564107804, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5238430350580386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8838472067299841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2826394707475328, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4638016864357324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.536172511918751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3824217594673725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.505517939068664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.43876197008073, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08705034150865887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4440512284865752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7611940482020827, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7233016289427078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9705425633632387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9420215110016125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7864086586626877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6390944734079904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6375913903664856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20944069212010663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4506592644965886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7998921727324961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17146525147633018, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12426498466417712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7082561208414697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44518615754060986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35548398101563533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2810982761854772, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.405320211277504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06023594792897912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21430007857865457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8055252904801953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.993210548042168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7414653786664844, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5103869178926213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8782987179055415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47762720891884175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024334543584964008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633875129982266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.449739434923801, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6640770690062697, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.41734822599321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08607172285735187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03389724168687436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2840639916953014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3754355777206462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7742710103512646, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5191781034924294, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8110271737057979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.365707083516007, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5295406751177334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4217791831861229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3944903726768259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7723012652709434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03457222443980568, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10948906501606737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6594163042569434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5655122431412105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2310215427733444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43794557495234687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.630493807649233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5139569949763632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23296209193290995, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0974778363722586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005058896837397742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22179152340856945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0443319141048188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7915226385635622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6574392290904791, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8968121456055944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.025475005324820055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33340462048349057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3451575978340355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8469931712329852, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0421982342580027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3156405185755313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005058896837397742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7139852524413443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5569108638409722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8400147243783569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10375754295041828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2882299613825028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2670514648346718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0401978691521523, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6543595746708397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6531452700666283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9488471877846663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22399661826013811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2798273426925719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2507330309661842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2635933241771051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1870439313377734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6788564900398031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0421982342580027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2052857575713556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6948127830855125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0101724269037897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3439891215769443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4227406908354419, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6540584750734901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4281881164979586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17841897295721032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14418335414033945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5170055398904864, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8838472067299841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.392282369376807, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5254638819889064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21244876121488673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0014412754537596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3587801308589894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.024153019292220815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7512018578626541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.010213755869327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5397657106956344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12251773022719281, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024334543584964008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633875129982266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.746678802478193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2720583842328426, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.018075627930690952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8737528381572749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3645621970994017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0819439110037708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7051245438806918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020546556453095555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1331180879692273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5419311606224886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7359494009783765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0645200322961117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2582743578264864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23996527954988156, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1763033772444607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7503647277514944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5853499028063364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12397834022715104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.251229776171016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7546986420480429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8931636286189215, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5024100905799092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6710785148281593, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1331180879692273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871926310157417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20660125085085046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2009507933087895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5371749830475365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34262538628397415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3983370358732453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.973451563079442, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3439891215769443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4662135329677484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8722517638534297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0549783271527757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2742912396881292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4505584699803977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17675688144384855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5089562006812981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48315544506895647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5254638819889064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9815451734032458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2728647514072913, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1380804272565891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06419748253804158, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8764293337370411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7198358235713032, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5069600639112497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043199769779589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7974670362565435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9916193726158349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5698719282115696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9456288042866289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5022335435026966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7495589613134018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.384269479830861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9134780010290063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12592758083915667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.28701386737166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17841897295721032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2832916947968347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23127940173246525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04362013905437623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03413764567058375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3637900009049182, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0038475675822096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8576462661371431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2031708409592543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7557932529056846, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.38900436194377486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.817847279002899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26727094719268285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3264258192382906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1626835385188708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7942849216231571, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0415443241680726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9214934015127401, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35705395831737435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4541636943704259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0807246573519433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08877436641619335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6073764897593616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48244405439853594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4249245924066625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5295406751177334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5494004662254102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5869598704485396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2291970037851605, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9635639719462191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9552663055778026, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6664535948753039, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043199769779589, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5698719282115696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2660590040723847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7336947782030627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1919039219526972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08796626028183185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22537937588036844, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4874058879153134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5181971410624343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8530050913560936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06641858442312776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6159104649152759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7321594275848488, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5170539033565658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5774842467317621, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18465590378903174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.047771616884899615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43794557495234687, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7977739878120548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6120352352458751, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7393078295003732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6360403834215993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135981185045887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30305781082583017, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5146587779948062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4009692740045863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9062552539962124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8882288184858521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7874290512994587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6594163042569434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.627858450152083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5827887736536428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.759772532400917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1303492465440952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09714197600125707, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4670688761950379, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353991107455935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6365224323607797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45005606947246457, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8336535797165512, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8575077982219648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10857332526961963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5046565800153601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40481281693971255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08600748894324117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08743885197743395, enabled: true}
species:
  - id: 0
    best_fitness: 0.46101780219206223
    last_improved: 23
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9972
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.193928532212342, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.367856143690453, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4575759415285583, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9741648198428419, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7292217462547583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4901395866787939, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8277378908127601, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.524322461991116, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.22028420370480073, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.978805907763861, enabled: true}
  - id: 26
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027]
    representative:
      id: 10027
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.46442870432297956, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2415795326381993, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.0421982342580027, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1667675365141619, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.005058896837397742, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4921829711072729, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.49348705823606265, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.746678802478193, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0056186076291769, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6698729844109321, enabled: true}
champion:
  fitness: 0.46101780219206223
  generation: 23
  genome:
    id: 2368
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
history:
  - [0, 2.558797384949664e-94, 2.5587973849496636e-96, 2.5459712521261805e-95, 0, 39, 1, 6, 10, 0]
  - [1, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233518e-34, 0, 158, 1, 6, 10, 0]
  - [2, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 200, 1, 6, 10, 0]
  - [3, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 300, 1, 6, 10, 0]
  - [4, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 400, 1, 6, 10, 0]
  - [5, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 500, 1, 6, 10, 0]
  - [6, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 600, 2, 6, 10, 0]
  - [7, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 700, 1, 6, 10, 0]
  - [8, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 800, 1, 6, 10, 0]
  - [9, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 900, 1, 6, 10, 0]
  - [10, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1000, 1, 6, 10, 0]
  - [11, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1100, 1, 6, 10, 0]
  - [12, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1200, 1, 6, 10, 0]
  - [13, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1300, 1, 6, 10, 0]
  - [14, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1400, 1, 6, 10, 0]
  - [15, 4.08733497285125e-33, 4.0873349728512504e-35, 4.066846949233513e-34, 0, 1500, 1, 6, 10, 0]
  - [16, 3.3000290132060385e-22, 3.3000290132469118e-24, 3.2834874102269553e-23, 0, 1678, 1, 6, 10, 0]
  - [17, 3.3000290132060385e-22, 3.3000290132060384e-24, 3.2834874102273573e-23, 0, 1700, 1, 6, 10, 0]
  - [18, 2.427230033640115e-15, 2.4272303636430163e-17, 2.415063387123163e-16, 0, 1866, 1, 6, 10, 0]
  - [19, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 1900, 1, 6, 10, 0]
  - [20, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2000, 1, 6, 10, 0]
  - [21, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2100, 1, 6, 10, 0]
  - [22, 2.427230033640115e-15, 2.4272300336401148e-17, 2.415063390439799e-16, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 0.46101780219206223, 0.004610178021920647, 0.045870692146360685, 0, 2368, 1, 6, 10, 0]
  - [24, 0.46101780219206223, 0.0046102867069905875, 0.04587068123584596, 0, 2400, 2, 6, 10, 0]
  - [25, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2500, 1, 6, 10, 0]
  - [26, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2600, 1, 6, 10, 0]
  - [27, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2700, 1, 6, 10, 0]
  - [28, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2800, 1, 6, 10, 0]
  - [29, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 2900, 1, 6, 10, 0]
  - [30, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3000, 1, 6, 10, 0]
  - [31, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3100, 2, 6, 10, 0]
  - [32, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3200, 2, 6, 10, 0]
  - [33, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3300, 3, 6, 10.01, 0.01]
  - [34, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3400, 1, 6, 10, 0]
  - [35, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3600, 1, 6, 10, 0]
  - [37, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3700, 1, 6, 10, 0]
  - [38, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3800, 2, 6, 10, 0]
  - [39, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 3900, 2, 6, 10, 0]
  - [40, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4000, 1, 6, 10, 0]
  - [41, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4100, 1, 6, 10, 0]
  - [42, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4200, 1, 6, 10, 0]
  - [43, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4300, 1, 6, 10, 0]
  - [44, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4400, 2, 6, 10, 0]
  - [45, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4500, 2, 6, 10, 0]
  - [46, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4600, 2, 6, 10, 0]
  - [47, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4700, 1, 6, 10, 0]
  - [48, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4800, 1, 6, 10, 0]
  - [49, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 4900, 1, 6, 10, 0]
  - [50, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5000, 1, 6, 10, 0]
  - [51, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5100, 1, 6, 10, 0]
  - [52, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5200, 1, 6, 10.01, 0.01]
  - [53, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5300, 1, 6, 10, 0]
  - [54, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5400, 1, 6, 10, 0]
  - [55, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5500, 2, 6, 10, 0]
  - [56, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5600, 1, 6, 10, 0]
  - [57, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5700, 2, 6, 10, 0]
  - [58, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5800, 2, 6, 10, 0]
  - [59, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 5900, 2, 6, 10, 0]
  - [60, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6000, 1, 6, 10, 0]
  - [61, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6100, 1, 6, 10, 0]
  - [62, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6200, 2, 6, 10, 0]
  - [63, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6300, 2, 6, 10, 0]
  - [64, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6400, 1, 6, 10, 0]
  - [65, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6500, 2, 6, 10.01, 0.01]
  - [66, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6600, 1, 6, 10, 0]
  - [67, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6700, 2, 6, 10, 0]
  - [68, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6800, 3, 6, 10, 0]
  - [69, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 6900, 3, 6, 10, 0]
  - [70, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7000, 4, 6, 10, 0]
  - [71, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7100, 3, 6, 10.01, 0.01]
  - [72, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7200, 2, 6, 10, 0]
  - [73, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7300, 2, 6, 10, 0]
  - [74, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7400, 2, 6, 10, 0]
  - [75, 0.46101780219206223, 0.009220356043841244, 0.06454249230688888, 0, 7500, 1, 6, 10, 0]
  - [76, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7600, 1, 6, 10, 0]
  - [77, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7700, 2, 6, 10, 0]
  - [78, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7800, 1, 6, 10, 0]
  - [79, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 7900, 2, 6, 10, 0]
  - [80, 0.46101780219206223, 0.004610187576373106, 0.045870691186200484, 0, 8000, 2, 6, 10, 0]
  - [81, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8100, 2, 6, 10, 0]
  - [82, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8200, 1, 6, 10, 0]
  - [83, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8300, 2, 6, 10, 0]
  - [84, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8400, 1, 6, 10, 0]
  - [85, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8500, 2, 6, 10, 0]
  - [86, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8600, 1, 6, 10, 0]
  - [87, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8700, 2, 6, 10, 0]
  - [88, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8800, 3, 6, 10, 0]
  - [89, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 8900, 1, 6, 10, 0]
  - [90, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9000, 2, 6, 10, 0]
  - [91, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9100, 1, 6, 10, 0]
  - [92, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9200, 1, 6, 10, 0]
  - [93, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9300, 1, 6, 10, 0]
  - [94, 0.46101780219206223, 0.004610178047428775, 0.04587069214379714, 0, 9400, 1, 6, 10, 0]
  - [95, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9500, 1, 6, 10, 0]
  - [96, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9600, 1, 6, 10, 0]
  - [97, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9700, 1, 6, 10, 0]
  - [98, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9800, 1, 6, 10, 0]
  - [99, 0.46101780219206223, 0.004610178021920622, 0.04587069214636074, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 5199bf02d75a27bf
