taugait_checkpoint: 1
generation: 99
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
  selection: random_search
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

rng: 10983058488881668938 13704668033877569846 14369156375937827550 2387577640621606982 17659618093219780428 12493374270137821140 2204026266953551132 6386092897648167166 8856808584087209605 1938439936486356833 14094883403838406839 2779707180302687576 15380968772884506988 2630180459877448967 7475815593182997714 5511642876938763312 3923421537577037818 5407350109912204001 14262136051233769112 5553293191760836482 10088861480121979774 3912256293575677599 1585413079903104643 1806288506836112990 588956418646579642 636634906175307789 1248505495322659280 845961753088855953 7915266383453915590 17896030439485550943 4935495326295838199 4283907272226737243 5919968006889101434 480299017071107420 7375306530869198318 14382738789344139920 7625534668798134367 5585143656838927120 15753594239477871783 7750929347338688981 16823379795924232352 17145901172155052279 3097005618277305878 15031339549865545088 2456501366929982299 14908031364480872661 16093896871635993720 3348454212238114343 8817599480639605113 13262796712771319073 15253609489308203015 5225364463699079965 17918574159947438867 9504759964713924222 14170856851669358651 3959427850851845076 9567791426318605446 15006564435031627629 12135672905754498677 10085539887369530117 300276857631612962 7450887971797159634 8978187737834446954 1847042656942990369 7537079024629931670 12344420509416804298 13826241965142500922 2425478346069125951 2900133828225921941 15974621894134825995 12965089945458550043 6439342190812687386 14674057099622356243 990184334651395908 10038179753109111787 3211927155277773564 14819888091706436836 14258231781934158490 4914071981508741604 8251224852995753245 8642848689886296474 14187543106272517047 8770494724011130904 7379267895202850467 12437300738137475800 2283552535120981320 6411294450859215692 6855017551681763813 6959886299822373278 13842772382328430577 7904159217515093267 8664130784845321280 15734323178615514516 8109646827290415827 2229334005631767841 17120326413823565718 11936855738626616635 12627820921772496303 14915065328123375562 11493091264850986619 12051489471535668153 7696273317811955402 18035718704328554889 10375243215441974767 9131005367418802584 5798297465720709627 6594336162222487329 14611591607370254483 7142275676348298738 9383509923815711366 17576563383059380625 16587087253005669475 13734614849658071964 16443351428795733040 784757593603889983 18220630660045502511 1929865381951564727 8053867224065429511 2485838867674768025 8435753896886550045 5807247463744587992 17181667011681238490 346006534842910082 13005986107784443488 7255567772552284941 1051970693862169116 10379974168395480181 5407562026158821639 12266168072404902534 9164165167807291986 11454062159002242886 282100041009325614 8774093325775898685 18090237482369403374 12229508622933581771 1784538811424234092 11416442394346745429 4590786014100517534 15861935190479473829 16715126860250545148 10656035311551971901 13818972157882536285 17331339989933348376 5414718106145369580 5677954412070210107 5628816164336222299 16524947732129106947 4494522712263448993 2660139211971936971 13438692529683610806 11214986074600444731 6120540834133302764 9575217398535054057 8300211544170526093 16163830850787737188 7070179531122562973 15224458778897786811 1359176007244343132 2921708352567490711 701699895869643662 17768269341548178490 9405091031648841815 17347731643358895923 3867393425574824759 13205527295017876606 4542219633133658873 4911408347239224434 11040465361147491896 2768061983394814576 2885053558608218381 10246468989481261862 746188196099677882 313394659620584917 2446052986150378297 1928787106938054877 686456635314805885 17327482461198368333 112419045093897207 1986866607689277376 1739992337850493431 11889064769796397834 14524375940677170374 18226669830028134625 8607230609581420007 7085713172747847551 12669334725008849577 16104713326806791076 2664747131404433860 11744286597765614798 3211928020279403229 17432093942486389823 8425145345479838763 4913714972235167036 6693879791966425674 5538739584363780130 14000001397165705262 396988626192056498 13664668384180116325 8527488040986320496 12698497116441777772 12998857579133830871 790933407061327078 11869930887628498815 5822988700572712013 3417712415828417814 17911999154413917727 6878483016580260975 7286501552345009281 17282849893335616433 11537512131094672431 12701731246641308503 14999688984020621701 15292580459017098222 14221053901881878785 9199563107431081850 17613185874203814830 15946773777917688786 17097181692060676655 16645120652322930387 3360262481576201160 17511116787043093083 9553045045520781086 1499093584437978829 8665718574951685455 3780424313092440611 15455156319826592027 11984457732366445255 15746792232417816012 2644480351354962539 7108895007393858228 12092356634028630895 1529407413037444703 15158187287249675046 12971235278395131105 15244394010989201081 5076498984598154749 4942888649215838988 8683229770277187004 5502418069408209318 2581969592770468719 15288359381640992727 615959230529153600 4618642155666051123 1547206865464270188 15810622792580733624 1149263999211284299 12483871804746051757 15227985860216097553 3440561432039784807 3085569089728159067 17437312832639880208 17829587600608460913 1681343326881059290 15749748417764664881 15208052721826395747 8942573250276943510 5002383820368461486 16424504024450590245 15429982207410721340 13154304981311846487 8001318508367947256 15664020491606531990 933335857172741784 14034855652056895565 1093182413561067356 4301315720670194503 608100772598485556 10490785564845703870 14134213717763747390 2472560617694671621 9951786705755601397 11250041019546920811 4749873881277421330 16674878630058918754 13477521804609152195 674141106823324263 11498424753434988146 4192977015171197932 1373135445801988856 351887125882877098 11986952460059812132 14191374439263772939 8553990271454066043 16299183455818579780 5719226181972569921 16374182543832936113 12351425690820889991 15115541825434360357 15044662376366261329 2028348851884758462 5683080642487789656 3491982569199667743 99182648920360312 5787287411125006410 10959671342199118059 1768975095422897238 951522636701483642 9877271228556541574 2464203001140004766 5700459941973134758 17716355084723289769 7619008517876519248 8952981395982061480 1022966598344888652 976124701395571686 17064723628228294257 1217033634125087417 16834047253480783348 5929368115736119441 10856771483550820190 13381722400074793531 7033340872378607160 259
next_genome_id: 10000
next_species_id: 1
threshold: 6
innovations:
  next_node: 7
  next_innovation: 10
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9]]
  splits: []
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5487715596394984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18011275217756784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9114033951434062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.639811352958342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3463043112024522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14777829911523832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6736287805032803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02016557537176733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6873096628875968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38293417205815294, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8140045707729788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12091387889781391, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5971957849752221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9581784910806657, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1930302154394259, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9395314788778109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22776854250102585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.731476941448072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5804176350644932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6897752533704959, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4786659809554852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24192256172554272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7594518079890329, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4652576841607594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.040230489352607535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6031067493689428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8788763265076927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.772322895951238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6816486672511948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7198535884837338, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07679624936320772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6259089881605036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6509100803724654, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8858140381952677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20147700388597056, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.053189411583455914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14816943480233502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44839722530908555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9624598915300093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29339411327007703, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8819086286123439, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7428704554676455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9599908978850515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05916439829235909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9930773984509111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6433077975930299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.553222589895972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06305937733187572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8858532119368236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.46892858830199957, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.888418807296196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8223002872646261, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6104427469734561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19988674469790757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3102684838910219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.843134785721223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09479455512001378, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48193263167094225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36787267438832827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12750123917175782, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.582726235227748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.865300301094267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32108008193076243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.951281649105091, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7895439975245286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8638490778288694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8830520373744744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8146361297019682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42529340899640955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9131812350514301, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9353563440533332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23587124419675853, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23828899507672974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8359647437632931, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8446107182262246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7256722664159676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1816955154304074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6792786795037096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.730179500375604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.894487659000504, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.21818572857618457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35666176282648077, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9176476321631435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22110505433291583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30336506112304695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47543954886249384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28510654421715875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2987396017060384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.533486133465229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1962316483492541, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2508884501289421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6299548246279376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8723618079259143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9793360762830314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2644185853145402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3937076101475885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2284551605644325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.621308208045229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27891393288548216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9443355699813305, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8433569740447227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9062193747875131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7740400987062099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7039555893700278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8217898444340788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8991815361808655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.31976021591433645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9784044410926676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6657732904607436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10905602256658997, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8708844864859946, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7457813655513437, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7509360293002787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6775725997551074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7550120302407541, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.864959098589333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9333657729944276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4725699701165813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17508412077329893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8553878112615039, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8789937194257722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7163250565363377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7628147325634131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.37602868650601695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508980366737326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05485416975490498, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26228358798731977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7822330691544024, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2852729305146633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6946974374135386, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07553235060353103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9249544871837831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6312380399581248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06694733296019417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26724489212382596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5617636356423277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6132119276959913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7518407306485682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17684383241312918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45795018549117383, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7348537441511638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.962980591737002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2105145096001486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6066624608339504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21457776218120017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6679082298072796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13170682491129782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7835836630351154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2960865986850061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5085607591381471, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09951998175559562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48782813364166633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7144012515079023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8408276284047682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7705561301521924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7418734099640139, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.397401420226261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6288951997450796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47450767765382573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9299730669172401, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.11261570252876751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35984765706218913, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5954751499192601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4821382381653876, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07130693737906624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4682795116376002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03159009120559797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14818983714603284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6656923560512211, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02755096655567324, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2951193757497046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3517818445880041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45865345206627683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7130465696587298, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1648546455718145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2982583495261866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19032342770046373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24150063041261238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32440322521826603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38277170579746334, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9135906524609383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24854845431357164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3742267748004695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14786517803449106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5882954779279594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04052025538130244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7182585098897261, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3573978253863781, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2605239370830341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9589336294452968, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29723891393898194, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5115503989535273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5538531586004269, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1550450301917734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37678184015139005, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.429782552764131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1994340679372899, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5826247954464705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04068413289276984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8727260497211564, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.13027276603577054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17174782321872306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9586609665652337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.969116385769976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24605121476740344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059623144682146245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.262494831450486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.018306201623658813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10055711639633769, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9989365299945954, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8618897711340225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9312271186705618, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08310432976664228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.034812642641185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8599796142974747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11080823505840987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5883000541040448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3952490155497743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5162315663750492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21108929253835806, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2705206744192208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6603941942881604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8969081006576134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9314529546384238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5417526887797952, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4793398500312309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.852515115112084, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9299693228550701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.677279051719581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05479724318930557, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7813540323023085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5546458745755785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6350851016648875, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.897155978924207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27407598069326533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004930320120455578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3394606963454021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23251727230304886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9492803427754721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0846867153423112, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2269587454891706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03437662261168417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5977715777688428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8240164431972237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01692598654550448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8417592438759218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8139311961804525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.845807913460342, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33523931422252806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7044765270929145, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19864802397020198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.73136229105165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.686213131784627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7817984357305858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7774516190116605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9099496447363953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8345575047597418, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37673876531449313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13944149832602548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.031750485653541105, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5195068248890562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0988223137859856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4927327525763545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.287801663635864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9734756609923942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5719290629369596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04795597779367933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9169461201837341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.751977366443308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7287717662986348, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31958562477510455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43189583298077316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10762352868890712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24230788157325134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7595839567491431, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6058458450893673, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31401838540364135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8566404499110691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6415031129259006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7354568286540142, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8486293478479587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2921263359389168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1851045327723735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13649377575314747, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.282031158656731, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3149555754270821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.637644479995997, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9208261282639623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.29152179324740635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4022599650495613, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4688255188525057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.047603938305404325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6330089038133098, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34332625875575595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5604306064626718, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15928801064859832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9902102710747318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8551282294432887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38110373734399206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8987662308966786, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8224761232781754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05360792187416563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6029153869613422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9587332406023874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9921430859288147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4852543620911127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5302384743184503, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5528544792349384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5235480039821185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24996874767056698, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6496604912633801, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.44836517770058615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17929682509560751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8539348380562264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.552715014994352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24749092630426683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2427174411339308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5061167895099163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9076779292747235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10928338411954286, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6138396867106501, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7397761213294831, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34594964403892403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7702715469213062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8135352582789901, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2264113805289396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3991464363666992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2861277424193671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7555830797880521, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08617378499638462, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.641029664758122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6679626233310527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31421139987511415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5873644449543223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1533286289853102, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4695585484326745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4624743062267802, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45803769753479173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7480685286500746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5380073388826989, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6673923297060751, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7677461537289036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28138282129234127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6878336834798793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26268421221824645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6121396462944977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33439261053437197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8257931746755733, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9112653622660587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.954538895431698, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.24262607018894045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08611711428781588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6794655922163793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.016761595749780644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6823776526314687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6793885909194985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16679277330749098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12054648960260184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14821106089807246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0437667575660432, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8749561910263235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36821226585645483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5483334196225154, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19706948094144972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5548781149931017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.591149904351095, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7818169462968443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830105610535096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33260961708804104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.590962896316183, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6669603183047865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8300462028189928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1080987544256975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32846928396817177, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5676129274931103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8790419330795507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8712866004798834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5930539458216242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3438365370923808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8792657511059752, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.620534972679913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4621483962316886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45660961040135506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6419912525914191, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19097336243659524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3234709897103287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5271836563255314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5368594598863159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7291056996148952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1614323000672695, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.486494642284802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7755727422486349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5203876057422492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7306530218588583, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8281224485552108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8291024162830083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48435966628487415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45956570673321195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3244180328850479, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3873358926954922, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16506543128959805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5236600765795694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7704876759927817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3345920185607567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35225683253084683, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5255690111933558, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45639576772952983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6772658658875406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7588689101062265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5892307316601271, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7820988752878668, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4810056226627413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6603720010401801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.392659423515791, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389625260083783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9707905162459363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.020485796060378147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.857106630265275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46672099799455924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6049832781313214, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.25644415070301463, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7636583033900104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7432186456859653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.139309042335239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9922412730405528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9675645343778148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3904309713162284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15267011135235653, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9152397164806592, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8374715345158026, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5781547882883318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.849046255183459, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4098220993812396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6171667962360163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.44619050644296476, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06021221486272976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1332147062782909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4108656243767037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.723082604289639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9706711172674625, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6346289191254881, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29829346718654204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16086559806753842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40277516292972093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5340862339682912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7034321757682984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13094582629071239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27909788108017053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.827272887745103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5693413412124848, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20702148399431985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.262976871122349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.26499357366500487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7701978692488398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3524854987567909, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6770780850099767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05401318630264429, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6584595246119944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7571856118340914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10190909911963963, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.29199975735854533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8620351809916216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6492234435305586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8274720045035795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9427972874634711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9661236711583849, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8485577496582182, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10735134204334984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9905302202613633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5009149727424396, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.022839548451416558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.614313753574149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8696442571663396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28487524436083755, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7358781311945308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61646412412886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8934179534490105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23531225931948785, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4398100183034923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23616620279406852, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7631296517034414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9446746311249725, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2552797990386835, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2123576681238477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6327759900875456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6852226425688304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3665184137157458, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4531720799145389, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7027263526889631, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9912577518138326, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8496629413748202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39859389848154536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20120135206788992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6538705720058107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5857403155669325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3620601999144517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6289545767201816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8176048483687222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8430406245166477, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3892656296529611, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5656283095287382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17217688770125972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9927840899245999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9974180432920843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.47637912248429304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8073621068074401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7772236314057432, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4953900144410177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6004856175712754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.778173893130159, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3274036360905068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5097586578826012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2044206771806718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22417853259313936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23539833809030308, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4214850628125759, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6316272492578776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9548908930450066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7577676731195038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.929945132441278, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7414550035598231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6008708828451825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7588424717318629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1435862272830397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.36142717186340434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6410623049074853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9627604005449635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2943627954236496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6301089127701505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09853020005969637, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9503472497423808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06878633285740188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7623006847796001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4314178356064997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7591508032397418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4716919180053667, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6516006574966557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4609713305266321, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2773067374207596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9734473860081729, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7968513734381666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.935637366486163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3050154343518805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.89716882547989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8168197224172233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.94975376474952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5479813856921028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7767093758126429, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6289049502851494, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5575955654342164, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1509061713370492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6737629181678688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.30568261464503577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.027053234961722294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1508338431594871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10090498295107908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12228475854153342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30704323352450724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.505627822840681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12893057759867177, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7827598786018821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27899760371930493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2972163827247021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6027846625421303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3467534830681578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3263434998421926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5631629732692245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3042962310163191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1013167921231819, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6001174496392983, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3675768942202442, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38741123853922943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44374910508515675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9045318582996789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3794154656393134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2618425422953885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6865456359795479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2962209603926671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9298062082867358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28666858098289194, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10325890836753526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9907655377795495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.255327126681975, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6892504131023374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2259989068149122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20014963137601383, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07712307706504062, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18344882506925675, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7599012663326365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.013100976540221687, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8771297382039851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5097040980616026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9345571084186521, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5390943791898211, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27528027605716443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11971420285344747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7950101761472403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04081473379960099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9498093884533552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9242229111104128, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07796099025484127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9085190216307417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0038707633041541456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8838972168481849, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3045554877946053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.353182675972056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.008084933396871996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5724782521824261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21066286853614047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7876814746527181, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7262410248447528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15593301417778083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1691397744184504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5655258940015186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1154166653669284, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2661229339355351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8508740027264943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5317037052279678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07050333290136934, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5118827746313965, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23623176880909647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9479474404036066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8844515748192217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.049166189896256096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44149081935750467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5284190351799529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8527618880542156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9811989682083322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06317020404461382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7431903432050575, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5528574278671383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05582970197921022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7877768147336677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7676865606826664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09994857767141108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3415852518280542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7746440353059287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.35016200387259744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5505046060968115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6091466243476029, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6213218463985475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6546971190758524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7558892185489037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9098496522581314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6102663614489856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2743138776730676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8867329254195451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4542092505230215, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16437911850018172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7544864026383797, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32170842972050506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8073030360043343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0679822191571946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39191211041637586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5566677317635826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7520699152158039, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.015323650423523238, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7700929728579171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5426176946412626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7367000548711167, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7996109993198903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25462421425255855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24602859027267066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9634554295394626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04405619730105759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2420906981991504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17235370937221073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23530241960174747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8524654275192418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8351626227541469, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8895415962616247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9173759821520573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05715885086951911, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3566317136753092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45768399770209856, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6408106621414222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45070985929137364, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5511931389743374, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6823507222738201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47066842741469905, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3419569610277102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5216426073114564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6532503317702789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19853614975274336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.736844840035136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7738406407777654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3283197096810868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15055731077112533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07933260482337001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7774351642275823, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6199613970037552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2906142477693785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38754207862435264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8418268645406053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.749088807633076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30149507615607307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8502073586724013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9294767299321707, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9669112893806686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.020926866497906538, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31965287015922694, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17222881372921695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9096038150312229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8217715849706215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8204019468094808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6669959919890069, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.916774874963453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18741416711442604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7768132489098496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42659580849784473, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3801492393022159, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6103027004047055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47541740710464087, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2925817341446779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2624382619843404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5981019504196592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21008823948260313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12818456173842052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28855565289254304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.010997210923340939, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24552023493985486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8129318214474817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016794102223561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47904953598227396, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7288146302483742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5230072866028863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18626665415383248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7463868809228273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6293616024547759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23280954858216596, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47658446990698833, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.007456422050264866, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5560614730138271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9329155560210942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30470558104159506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44885744975302844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9709874288182947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9583176349401583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18588487437228673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8771603079578083, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9765951629550795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3486575127850915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31697831428577117, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7670941068698918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16252505126072614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0826841000658678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6389964369593826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4182325972992966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6220144791851427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7277913838756576, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.48348234779625976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2815926416486787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.518491871526024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9612794610418565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03930228092960264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2410426558160237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.937677673730775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10894314944480343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5978194598998148, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2900790312114492, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5892878927860459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0979783368639493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7740160570872705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6865149770257137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24914143981789083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.021153225474799697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23107990278853086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7061069576267196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.19551713908245216, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5040774484320183, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09323294649525371, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7542722987624755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45411980608689806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9891238624798082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22620384112347702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6854211939336541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6667021734685881, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.05785625035425013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28221919794921124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43367134048695766, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5624769529111626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06011313860371925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.045197649614191704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9690515245511879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8013595009804395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007407053013638754, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8548714337629768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29013700930273956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22805611075104015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5468598777783882, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.67265252949432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9384265240525709, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9194645802384795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.505736262173307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3179644512048161, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3724998854202417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7337520291972868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5071921738649299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37186119721599376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11273189240264836, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9030040427530552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8399777934021031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8238837640818297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47451434402197323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3173507014220691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5297747796700834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9416244572594672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6334088148447059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8196148527207949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06894728491408242, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0730400121767516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6119109499132398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8805751281944632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6469219766409973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14697484181916587, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6247437202529398, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6513229226454642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5615462350684308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6633911092100866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3405327535474283, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9822659640145353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9862414945817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6587804856463317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3908926873477445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9414423574427264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6363225824302234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1339393401056146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12804482045773424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3488873523969238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5125458164810679, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9030027386016577, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4785515623687002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4958005654290156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5267183772507626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4360290433177314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.786141681391529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04855033344631998, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5502887339259408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8369835972588797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08001573445241528, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6998921512053036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8974539037189657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9637128755447324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41751362644748813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4851174406535226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34154545091065924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6433220111882951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17953369754324555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.013906518314448002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08972869157606422, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6494721250756637, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7233254876491182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22042637555744227, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6464454983855539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6403911793484518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9066623310363908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9188993543647714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4381222318055378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4689606275737397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7746619017224015, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41213387332249596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37285777697952804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13895118243371285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9058928405728648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3374160001502984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21265566772841993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9421274480700415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9079379103029082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.568957460818243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.061517152161218336, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44215908916168356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6522600293091194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14098839752914794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27278934944225575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4984454424688807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11436488820096224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5466799494613632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26269789039878266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6084470725674478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8137424809050817, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3670325777077077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8861401462639726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7837930928702377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.873114399544787, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4143265191863408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2645454179662081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5897568665499398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5086527371266167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08666639442144164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17241539434558906, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08087655449057674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5102901814440524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6989716449753243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48252377584748585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.310962573263315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5036934541669456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5568380077059487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3757448100651164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17420595212060452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12810993548940885, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.09286735542731317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2266912134212884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30105801084488126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17601243520258425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06213372806761597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6838296372381496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48243997763213464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08008147272391097, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6200158133821028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5649972606390621, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4269442465274911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8371660000667209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6682890046119829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31270596029681075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37755125269113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9635387163376143, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06812223068498646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.667309131077509, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05585800447929645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2202832725432271, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5051145853627441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32207042703259114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13217635984384124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8329868253969488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9173612802447317, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24763169306856825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6030823131830707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.10360756285270023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998000067018171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14465034723383807, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.931282186683644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18578776949516418, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0897078015555477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5609726866960147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.047894080791669236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6999797444426374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1506077734783695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9127586599101181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10393172876189993, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42213404809139954, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5272104917497467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8836141040294185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9567971181130628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9661550775429026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5902996914672141, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8003337372632762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016126097760891245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2288664039954753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.784770083464142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6099999466475117, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9523221142457599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17194846974280087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04546142830844313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5452290491252638, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5194903869599183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.658571152557788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10561254075776882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.988843646354931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8862477992959443, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5870673508091557, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036227033783896356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8804238092677703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8260973442290349, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3289717915812558, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7277255836375061, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29447455305485026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6870751284132617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08217329692233322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25729604835523623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8185492008489041, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7775254966093796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8493576445869842, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2441203896511286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8026931716723216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.666461392893569, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9684198817038572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49606270273301667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05231682759694123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17314553590409498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5226079480595276, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.024425348205939557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8169949663384688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.312963699968297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28236239766628124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8834720966961076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05958742790266802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7166571568843036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06081877614683773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0029386281546623927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2776017412707805, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2596878919674035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0674257903720561, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9689721205220811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30313541300733626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8338061677184305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6756472746236049, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34035126274519345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17370954688031182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46518433389320557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07332879407451731, enabled: true}
species:
  - id: 0
    best_fitness: 0.009012068556838334
    last_improved: 74
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9842
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.660781600509708, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.645196710231345, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.43655205536738184, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5946472160018341, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9208268100181445, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.005077011407761622, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25189242222887964, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7778934094767616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.21420450025919813, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.898714121356216, enabled: true}
champion:
  fitness: 0.009012068556838334
  generation: 74
  genome:
    id: 7476
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47513905011826396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8345697244555483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39629161079549724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3159582678813946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7283846254989839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12821468187388252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8691439470402387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5752305036236014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2858308428819465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19649991498001018, enabled: true}
history:
  - [0, 4.7653047352990874e-15, 4.765304735299087e-17, 4.7414183456072775e-16, 0, 76, 1, 6, 10, 0]
  - [1, 2.3909944474399194e-52, 2.3909944474399193e-54, 2.379009437394403e-53, 0, 181, 1, 6, 10, 0]
  - [2, 0, 0, 0, 0, 200, 1, 6, 10, 0]
  - [3, 1.2700517475026267e-169, 1.2700517475026267e-171, 0, 0, 343, 1, 6, 10, 0]
  - [4, 1.0987316461900133e-202, 1.0987316461900133e-204, 0, 0, 493, 1, 6, 10, 0]
  - [5, 0, 0, 0, 0, 500, 1, 6, 10, 0]
  - [6, 1.3733973170787573e-144, 1.3733973170787572e-146, 1.3665130766493007e-145, 0, 695, 1, 6, 10, 0]
  - [7, 7.661152629140022e-23, 7.6611526291400215e-25, 7.622750619750674e-24, 0, 798, 1, 6, 10, 0]
  - [8, 1.8576756145520317e-154, 1.8576756145520318e-156, 1.8483638986985932e-155, 0, 823, 1, 6, 10, 0]
  - [9, 3.0808428346864515e-84, 3.0808428346864514e-86, 3.06539991621297e-85, 0, 958, 1, 6, 10, 0]
  - [10, 1.912788047211438e-106, 1.912788047211438e-108, 1.9032000768230853e-107, 0, 1099, 1, 6, 10, 0]
  - [11, 1.7875020770774237e-47, 1.7875020770774238e-49, 1.7785421104940252e-48, 0, 1142, 1, 6, 10, 0]
  - [12, 9.389618742948202e-40, 9.389618742948202e-42, 9.342552688454315e-41, 0, 1268, 1, 6, 10, 0]
  - [13, 1.8134826311702205e-43, 1.8134826311702205e-45, 1.8043924354254307e-44, 0, 1342, 1, 6, 10, 0]
  - [14, 2.4990967948404377e-13, 2.4990967948404376e-15, 2.48656991497965e-14, 0, 1435, 1, 6, 10, 0]
  - [15, 3.4495121871107254e-25, 3.449512187110726e-27, 3.4322212903213553e-26, 0, 1525, 1, 6, 10, 0]
  - [16, 0, 0, 0, 0, 1600, 1, 6, 10, 0]
  - [17, 2.4994187291760446e-63, 2.499418729176045e-65, 2.4868902355991608e-64, 0, 1755, 1, 6, 10, 0]
  - [18, 1.7915864142221563e-85, 1.7915864142221562e-87, 1.7826059746419423e-86, 0, 1820, 1, 6, 10, 0]
  - [19, 5.356045331480534e-236, 5.3560453314805345e-238, 0, 0, 1924, 1, 6, 10, 0]
  - [20, 8.72849265031246e-182, 8.728492650312461e-184, 0, 0, 2035, 1, 6, 10, 0]
  - [21, 3.222567827059167e-305, 3.2225678270591672e-307, 0, 0, 2132, 1, 6, 10, 0]
  - [22, 1.9357015841653923e-80, 1.9357015841653923e-82, 1.9259987582319472e-81, 0, 2288, 1, 6, 10, 0]
  - [23, 0, 0, 0, 0, 2300, 1, 6, 10, 0]
  - [24, 1.2700517475026267e-169, 1.2700517475026267e-171, 0, 0, 2442, 1, 6, 10, 0]
  - [25, 8.585659813276763e-153, 8.585659813276764e-155, 8.542623653481537e-154, 0, 2553, 1, 6, 10, 0]
  - [26, 0, 0, 0, 0, 2600, 1, 6, 10, 0]
  - [27, 7.455076630847621e-165, 7.455076630847621e-167, 0, 0, 2754, 1, 6, 10, 0]
  - [28, 1.04237435028833e-76, 1.0423743502883299e-78, 1.0371493832990622e-77, 0, 2820, 1, 6, 10, 0]
  - [29, 3.9719655601385834e-288, 3.9719655601385833e-290, 0, 0, 2991, 1, 6, 10, 0]
  - [30, 8.426971418219748e-10, 8.426971418219748e-12, 8.384730693985203e-11, 0, 3064, 1, 6, 10, 0]
  - [31, 0, 0, 0, 0, 3100, 1, 6, 10, 0]
  - [32, 5.704835574683746e-63, 5.7048355746837464e-65, 5.6762397275692446e-64, 0, 3266, 1, 6, 10, 0]
  - [33, 6.854464963470164e-38, 6.8544649634701646e-40, 6.820106526740298e-39, 0, 3391, 1, 6, 10, 0]
  - [34, 2.4990967948404377e-13, 2.4990967948404376e-15, 2.48656991497965e-14, 0, 3435, 1, 6, 10, 0]
  - [35, 0, 0, 0, 0, 3500, 1, 6, 10, 0]
  - [36, 0, 0, 0, 0, 3600, 1, 6, 10, 0]
  - [37, 0, 0, 0, 0, 3700, 1, 6, 10, 0]
  - [38, 2.4727572089976976e-222, 2.4727572089976973e-224, 0, 0, 3832, 1, 6, 10, 0]
  - [39, 6.499347972056854e-19, 6.499347972056854e-21, 6.466769581580973e-20, 0, 3934, 1, 6, 10, 0]
  - [40, 1.0344672656383548e-152, 1.0344672656383548e-154, 1.029281933408201e-153, 0, 4044, 1, 6, 10, 0]
  - [41, 3.994615202536588e-86, 3.994615202536588e-88, 3.9745919425990236e-87, 0, 4129, 1, 6, 10, 0]
  - [42, 3.036634867361821e-27, 3.0366348673618213e-29, 3.0214135441049394e-28, 0, 4293, 1, 6, 10, 0]
  - [43, 2.73338804455717e-233, 2.73338804455717e-235, 0, 0, 4399, 1, 6, 10, 0]
  - [44, 4.095434637402029e-46, 4.095434637402029e-48, 4.074906013706338e-47, 0, 4404, 1, 6, 10, 0]
  - [45, 0, 0, 0, 0, 4500, 1, 6, 10, 0]
  - [46, 3.525607699953171e-71, 3.525607699953171e-73, 3.5079353696197707e-72, 0, 4626, 1, 6, 10, 0]
  - [47, 2.566078915434438e-32, 2.5660789154344376e-34, 2.5532162834814452e-33, 0, 4788, 1, 6, 10, 0]
  - [48, 2.0110654175615254e-250, 2.0110654175615255e-252, 0, 0, 4825, 1, 6, 10, 0]
  - [49, 0, 0, 0, 0, 4900, 1, 6, 10, 0]
  - [50, 3.9260214798881996e-17, 3.9260214798881994e-19, 3.9063420502995e-18, 0, 5069, 1, 6, 10, 0]
  - [51, 4.204668890625806e-85, 4.204668890625806e-87, 4.1835927233657074e-86, 0, 5180, 1, 6, 10, 0]
  - [52, 6.722303213283694e-39, 6.722303213283695e-41, 6.688607245638758e-40, 0, 5220, 1, 6, 10, 0]
  - [53, 6.375094896851272e-81, 6.375094896851272e-83, 6.343139332729539e-82, 0, 5399, 1, 6, 10, 0]
  - [54, 1.4999777142763357e-94, 1.4999777142763357e-96, 1.4924589816448569e-95, 0, 5498, 1, 6, 10, 0]
  - [55, 0, 0, 0, 0, 5500, 1, 6, 10, 0]
  - [56, 2.3504917801959764e-135, 2.3504917801959765e-137, 2.3387097923173645e-136, 0, 5621, 1, 6, 10, 0]
  - [57, 9.935490416963835e-160, 9.935490416963835e-162, 9.885655504183755e-161, 0, 5799, 1, 6, 10, 0]
  - [58, 2.3674235746429555e-75, 2.3674419014485985e-77, 2.3555565309590332e-76, 0, 5876, 1, 6, 10, 0]
  - [59, 4.305969445668355e-94, 4.305969445668355e-96, 4.284385503004976e-95, 0, 5929, 1, 6, 10, 0]
  - [60, 1.8522699839590787e-90, 1.8522699839590788e-92, 1.842985364168959e-91, 0, 6019, 1, 6, 10, 0]
  - [61, 0, 0, 0, 0, 6100, 1, 6, 10, 0]
  - [62, 1.8031778073548484e-58, 1.8031778073548485e-60, 1.7941392651875351e-59, 0, 6259, 1, 6, 10, 0]
  - [63, 1.5009887257269686e-26, 1.5009887257269687e-28, 1.4934649253370085e-27, 0, 6388, 1, 6, 10, 0]
  - [64, 5.054572192241756e-94, 5.054572192241756e-96, 5.029235831229023e-95, 0, 6414, 1, 6, 10, 0]
  - [65, 4.7951398493131285e-196, 4.795139849313129e-198, 0, 0, 6591, 1, 6, 10, 0]
  - [66, 7.106075935767393e-270, 7.106075935767392e-272, 0, 0, 6634, 1, 6, 10, 0]
  - [67, 3.189510964433026e-61, 3.189510964433026e-63, 3.1735233401246813e-62, 0, 6792, 1, 6, 10, 0]
  - [68, 0, 0, 0, 0, 6800, 1, 6, 10, 0]
  - [69, 0, 0, 0, 0, 6900, 1, 6, 10, 0]
  - [70, 1.8147916246269756e-104, 1.8147916246269756e-106, 1.8056948674701537e-105, 0, 7056, 1, 6, 10, 0]
  - [71, 5.4974810805269903e-42, 5.497481080526991e-44, 5.469924610855684e-43, 0, 7164, 1, 6, 10, 0]
  - [72, 0, 0, 0, 0, 7200, 1, 6, 10, 0]
  - [73, 0.0008850023093744982, 8.850023093745068e-06, 8.805661796379701e-05, 0, 7335, 1, 6, 10, 0]
  - [74, 0.009012068556838334, 9.012068556838334e-05, 0.0008966894996397725, 0, 7476, 1, 6, 10, 0]
  - [75, 0, 0, 0, 0, 7500, 1, 6, 10, 0]
  - [76, 8.284843317084802e-136, 8.284843317084803e-138, 8.243315018896115e-137, 0, 7691, 1, 6, 10, 0]
  - [77, 0, 0, 0, 0, 7700, 1, 6, 10, 0]
  - [78, 0, 0, 0, 0, 7800, 1, 6, 10, 0]
  - [79, 1.240131738568565e-149, 1.2401317385695005e-151, 1.2339155002329045e-150, 0, 7972, 1, 6, 10, 0]
  - [80, 1.852269983959078e-90, 1.852269983959078e-92, 1.8429853641689575e-91, 0, 8000, 1, 6, 10, 0]
  - [81, 2.4961257685018275e-05, 2.4961257685018274e-07, 2.4836137810974255e-06, 0, 8198, 1, 6, 10, 0]
  - [82, 3.005601568293559e-38, 3.0056015682935593e-40, 2.990535801400046e-39, 0, 8283, 1, 6, 10, 0]
  - [83, 6.9443932373947145e-15, 6.944393238494981e-17, 6.909584029524865e-16, 0, 8329, 1, 6, 10, 0]
  - [84, 9.690448257409986e-59, 9.722344915044548e-61, 9.64160592541982e-60, 0, 8441, 1, 6, 10, 0]
  - [85, 5.2056480334162313e-306, 5.205648033416231e-308, 0, 0, 8505, 1, 6, 10, 0]
  - [86, 3.00706219505815e-189, 3.0070621950581504e-191, 0, 0, 8606, 1, 6, 10, 0]
  - [87, 6.0259001253775575e-210, 6.025900125377558e-212, 0, 0, 8730, 1, 6, 10, 0]
  - [88, 5.873160429698905e-56, 5.8731604296989044e-58, 5.843720843662108e-57, 0, 8826, 1, 6, 10, 0]
  - [89, 1.4469494530167064e-61, 1.4469494530167063e-63, 1.4396965278799184e-62, 0, 8986, 1, 6, 10, 0]
  - [90, 4.730236924675996e-80, 4.7302369246759957e-82, 4.706526314590469e-81, 0, 9075, 1, 6, 10, 0]
  - [91, 0, 0, 0, 0, 9100, 1, 6, 10, 0]
  - [92, 6.661958752746595e-18, 6.661958752746595e-20, 6.628565265505356e-19, 0, 9232, 1, 6, 10, 0]
  - [93, 0, 0, 0, 0, 9300, 1, 6, 10, 0]
  - [94, 5.341872075579183e-200, 5.341872075579183e-202, 0, 0, 9415, 1, 6, 10, 0]
  - [95, 4.08733497285125e-33, 4.0873352807218605e-35, 4.066846946139313e-34, 0, 9566, 1, 6, 10, 0]
  - [96, 8.585659813276763e-153, 8.585659813276764e-155, 8.542623653481542e-154, 0, 9676, 1, 6, 10, 0]
  - [97, 4.039285631619507e-198, 4.0392856316195066e-200, 0, 0, 9781, 1, 6, 10, 0]
  - [98, 4.0878384059608195e-94, 4.08783840596082e-96, 4.067347858852976e-95, 0, 9815, 1, 6, 10, 0]
# checksum fnv1a64 670b365f1c83d42a
