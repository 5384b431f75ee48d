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

rng: 8432704027391739221 3313554341708068848 4771362761273369304 8724852028981510310 17609100536954799697 2147684770161053347 2066185441220500514 17114054132037587212 18276853695080577437 16712082970210016109 9753237311660849766 591689160381704581 2461796495013964668 16879925250763514059 2972009680938737019 11100830216829395015 5554601926918278672 1767285355862508628 701094892300501316 11650464519510648135 17084318536302825403 7942722651939463651 6758581406057472777 8681023191286836773 15664287557301687467 17348990787708462492 1943302424325888576 7970320445985581694 16529479887442944159 558572112828446548 3292557651805482326 13480477652763966928 7725430135453484469 2541837257608023698 5916308157682005263 16033366624693764536 10441124720195734884 14664571862789702443 17283867376814841520 11955353096446644352 16487608615020075324 11566001728633888129 7855432720318443610 12943854868529726006 6782422682663219474 13446030495468963779 11415451683218333519 10743435443383301046 10173749248550447280 17188417131633649347 2826382969946809540 1623313796718084853 8115609509506106078 9789873053933674229 16200607162096374313 1633769859394643717 8282914366097368836 11718999973324465414 17780202509251494177 3314564491116614498 9401279869556853373 6061587883830462739 7210960798938831964 7982320769748506760 12853307275634139940 6261680372767687766 8603844069742740752 7681795374260298361 4488651637216997366 7986275547937704722 13406464395734413855 5052482128215364702 7823617637142106774 12252366073196447077 2228159469297132207 11175329036513155559 12776097041126026686 12044136282282167706 7837791708086343856 2399177331990288083 10643125986849159659 2659977754827817265 1991862882634202860 17461434986480343092 5861254480520027482 3837370860372204990 5719973974214795453 7919520171826711392 12113418466806360712 7794688741722296575 18232726296342183796 1292468999126669080 6683220599199096709 2939393776253598923 9885223393546216947 13891285169176394880 946873855704515782 17125585528565136347 13767612935360342291 5480596245300496323 15627528180536868179 11950327220489095744 4774284457324751460 16677199120781024134 5906231230942367841 3116030641087454495 12651245289720884515 13645038433848354028 4229466641940910599 15634396256545243798 10680021241353818119 17614146661171535560 13330118408155872416 7369413886287433457 7158806760495763992 3774301576612695128 6548373808190379723 10948258055283567134 12661986308357084963 11761076131494378903 2819910013104607967 11902467622364794014 17964415037943349404 17007537828454314723 18363451292560481158 11391622155120427239 7426458736265061552 4693888670951519625 223791832185865839 17734259682925973043 2919563056405077354 7638816905328160393 15798666991221179424 10410315948985618893 11711362755691717493 15592705802881792650 9459057615060255017 16174463854696926454 6003636066994190817 5109775315990366118 7139298516558375633 7120011090015661079 2745706281415599516 2619860395831001445 2374445720448479768 18435642401337924371 12285801771047635712 768469532272313400 17777840506983846563 8343403215613153447 13722253523979126495 9976321494206264462 16907507737723673248 15013488091922605762 15901873095190106127 13827587459675087129 5144847841071956378 10459098126871686684 17290063414049824737 13549407814777002569 3982100344691473612 8968130110062523981 9476587790633849834 17443187756348234239 2623773230889127890 2722610941311486297 12942300710983702140 16963237285905567424 12446369743965137066 8180844891983207045 750316401572585695 6715143631626446110 5198981242318226306 11420974544120686326 1640077198446596999 1395678463770585391 16408394298664668334 4641982834699195597 13531174906599007153 12397017356661235278 3836577641855688098 14015572670843733736 17471713834536741777 1848711722634420032 16616746568702598524 4942221936067636728 16824893445517633187 8695033989222743757 15498930830290594027 3070687879086211518 11271820982594219766 15147981613943054790 14866419195392186895 11955115205151980773 5241278627930967558 13524711564274117289 10732580376586585696 10648797584408229639 14682667784238058423 6854787384476835472 5085274370878645221 14099607076258115094 16595104831647639324 14880741507562638654 9322090278720118854 579671761100708895 5967713942864869933 14683968677281530956 13868837299130971493 473274416818963803 11599181815837098277 16693507673385041331 1344886444405631288 8955536626385805552 16078067637399547043 7568465670362654710 11643793991958348739 11421738295632414368 3218103810104858779 10729632648720556831 5853808281570442198 2197831909202606172 10729465836048369237 4186656301941899909 3825069138487812643 17887662190772080947 6645609723908626004 12991424929624161316 15962878550112045897 18375982345429885125 6509660895357416366 12780320511631190115 14796666821533587031 14511616275577145785 5723450666306908753 13013970082176535206 905889308997482131 14102029803117677543 15974277718608967441 7705761922994133821 13252503797578119917 10336036090914863656 1277376478293717677 17257141181108157181 12479722587953226318 9214376559999586540 15547967557756934603 8304088623186555701 2983187716993858018 7314229652204670163 3870792580644981809 4515427394174725132 11047443865355044719 11421662085438340953 4552268173436220291 13130221557113068999 6834979646460876092 7457373220203667180 9253018303184195870 8411636591699447616 9136101815564052646 15642848977893293882 7086480203783775480 17432706353487817324 3684807237425414938 12624086137980165958 5195655695331337204 12141738143095876041 13058071695385034864 4995664865042136743 8918119047383104888 10525767695224896886 5978294687547819050 9788738664443580872 18417837533592363673 6390058982038676941 17912691234431838217 9869022600784522211 8718655323480844859 11920187310343692589 16226240264471775874 14483645345830122488 17617035680257199089 1146117335009030427 15319308724183534139 13494941497584375854 915913726976705653 1859248806469126234 1879682844538363110 16249542746928731822 7759850165682315616 15850914530274715919 10353555462704337272 3528624264749386729 1606944782977873908 11230908014439661759 9272085817409597408 14884091955201853255 13603527750425425945 9951413939023132113 14131903432644005094 10486252894673104637 7829870375393744367 18189118290507005835 1727396144171563241 1859170113248967473 4416051965864574612 17202787337495892551 1496746563720542452 13076956764797081978 14424473975139048486 436842064201259610 140
next_genome_id: 10100
next_species_id: 190
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [0, 13, 28], [0, 14, 30], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 7, 25], [12, 7, 27], [13, 7, 29], [14, 8, 31]]
  splits: [[0, 6, 9], [0, 7, 13], [0, 8, 14], [2, 7, 10], [3, 7, 12], [4, 7, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.040537865497722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.922792421063067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1735342422205959, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3964859623681836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2131651748567372, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.134207006958225, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.040537865497722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2529248177891894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.922792421063067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1682204348167258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0782436065027463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3964859623681836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2869607616001393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6546848893061227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8083085160942779, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41794049788287313, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.084536566256682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8155232982321734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7405149574703329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.1265070231020653, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5405991164441133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3708266533795834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3954664687852397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7668251984855816, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9759082760627756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4675389934947354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3999706118828179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3964859623681836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9512739553575367, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5559803669251717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4481925144737007, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3395374544403373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.307309710204806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4433868863583121, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32317518261169015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.291406008407792, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6071443217694301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.040537865497722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1612175013384185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5057006296195219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.922792421063067, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9341385635257871, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1682204348167258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.583588423107218, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3695053624616822, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3964859623681836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4048428731039694, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5241708580801223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8155232982321734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.029539599284962, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3268590810173986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.175286093844521, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22400854319905536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5559803669251717, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5275569275380048, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5912281960552548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.040537865497722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1156449115181057, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8001208752247888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5463004293243245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36346928856270316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1682204348167258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4670245260106567, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8478291823906204, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2829377738855092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0719966542435677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0367176733347563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24418377103293604, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3510314546052409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3148211551365185, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5050850077354223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08449310116921149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4661796268457756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.345313680949431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2474261956473391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.848879490762506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6575055942204896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5838892333343935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7332470731933605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688115677947306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0504498926371773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1283612339248794, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21078021526450463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.684513677722275, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5573576130327569, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7482564032714754, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4866549078557165, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22482169090494986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3141689021367475, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.042615563872906895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688115677947306, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4283919161858004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3258737053005268, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8712037447169434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2187027041423364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8576642401065788, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.867885538058605, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.91201127397225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6672489650938669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1747110477456117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9169521243816721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.195421747717683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7366645442596065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22683585777851323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09350949209559123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.860277342608852, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8700918002602893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6134469395068884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2723370971319734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1416968101247016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.1579122263583725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6355301370166846, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.193392561840768, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.461718613885607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.794141793397112, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.297138376507931, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8313232154952739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7230234341859405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23366686829600625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0016275878424703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.377652628462598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1688193547242764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.461718613885607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4505841127806605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0040445220979277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08184722934922739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23366686829600625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.026584241438133427, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.041875168533534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19686886213348503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8313232154952739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2752067773430955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.805554854050869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4430990162973658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0016275878424703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4733362680372053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3874041626009466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.827124797724998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.586191671782043, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8313232154952739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7614506545197237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23366686829600625, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.050171618276385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2592534064961465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0016275878424703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5018200919827437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.461718613885607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.815653080465302, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4217307655505964, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.986963032729141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08449310116921149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4661796268457756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1313810609664006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2474261956473391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.848879490762506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5854081076959652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4678028275483082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0387915099077538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.40078085754336124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8628218963923615, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2420346579807402, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6188149697687846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08449310116921149, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.848879490762506, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0016275878424703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9614586335539204, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25067589233702947, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6989742702874595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8656014224566067, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8084411068626323, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0040445220979277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40460857664895356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.710072988000726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.106582091595059, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1533618477091754, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.646469124643871, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1297933485348976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3449285080493283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3981462647452139, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.041875168533534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5631729729080615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.91201127397225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656821133291047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1106547439751453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6299191480170063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3264159618121474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5888059615038053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9169521243816721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.195421747717683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9637319516745493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.464112808916827, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.228487197292528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3528015376561364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.45877995120469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.129061042941367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6980011138427649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1045289388883364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11218853342542101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9990759263139521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6831422815367936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2653591457694384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639963572341041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.184251658244168, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0249305098408583, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.850890423851581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6256067369804201, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12149226355029963, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8425693399111296, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.125917742453432, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4081909924685592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.8848645226513625, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07168073120789842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36970490070182227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8002995722129427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.792312077900137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.18558959997979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.061008018256667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7496259123281506, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639963572341041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.184251658244168, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.056624801418996444, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5002786587538419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22104414968940833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.880841339153808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2505750324886836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2847066446928829, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23607662398562532, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2500413814336215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6221403415745148, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.427991674222336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8682737078511127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9686784869838854, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6809413585139779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1960186515524318, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30981662332384374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22940192133457163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9421187064227903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10428933996760359, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.17512265824839, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5008382450583758, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2614431480478007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3921205092141027, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8323830146815177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0645832766935767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.688057006140961, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639963572341041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08013453911642798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.368461612298023, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26118336748789506, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2890965826444314, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.56383545655098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7312143341591613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6092977060009108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.306500815875582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3359404237314534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5912653067357696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.42924639051889113, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.445761216301527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4040525837626119, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0744449646928595, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2898925749003768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7749033792523778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5019989341671113, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.048765747049023, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8639963572341041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.184251658244168, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6980011138427649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4302938296158936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8697914893238675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1488494774118307, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6941375447044222, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03226620223876914, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.388646969040741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6086247652571153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6340236785301114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1098776315085463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.22089152927622058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9368578752207537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.033792557066274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8702487921970571, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.935089149988848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.110522676585266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8391452128198282, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.004004055556857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.184251658244168, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07261829905058947, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6642858382575865, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9979409441517382, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.551291771457108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7737748284671102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.91924238819761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9903251188224607, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6980011138427649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9335278457133518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1722625007790024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.027436715877658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4485989700847881, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.664204779973821, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7527777342219605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28724585457068774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5087284867299071, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.00970817293078, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9258565240345455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9624710785902155, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4686884047422927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9131811022048097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3331525953010155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08425948385546067, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3572988235084713, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.676947573296955, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16621537213343887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23841168144582447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0036067572235905, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0721298024325352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.496008714339168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6158704740513536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22721591112292994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8503163824959543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1182145097345955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7925652768709535, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16252068495407984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36415666177778105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06097293569926565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.307585043692612, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.2548384533919394, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.449871755133578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4266695231359607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.121193589401467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5635610887812952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3923246163016434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7096226878247478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2863567421930817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9221437660729137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6782901255390571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12971147848729614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.154827816344659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5775480663790464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9051974666272986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.15881576257555974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.608299651777723, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5815826225028886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9475435813814326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6920135044399496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.344185651055382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24758551712847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2014804265361905, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15446838674245966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5585925129765252, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6219516003856387, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9422998140186033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27970949699043096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1812591714715162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.769017990506138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19238090605215627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10293595666034316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1252538859857556, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2969613090423464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.049983209020981745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8798409010045313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.108223399709105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5815826225028886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6678133238992823, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5493625358103316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.467823662384697, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38771731053529496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1803138002974916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.5867908594157565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4455250138592929, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0915431731735137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.111675703563785, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6377391214464166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06300223429610541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8935055128515252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46735039269959444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38241654080057075, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7274086495778274, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24556809112732497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8461604490083867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7130397407571445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.025102496840513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0243733189938653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3841963002891586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7516816880573174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10052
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.293334265740218, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5065768975543163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.747407240201369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8437414705033173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26971578001373375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13660495332809686, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8706861364176757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5815826225028886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9096465046084057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29284047040740213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8250899720672025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6505459862418745, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.97364110761351, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7639940264975751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2985100815897255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5966572610071641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9547268762966343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.524547104544524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.266899454772337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062691536661233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6872897726989532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18883347151461277, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22393958051835675, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.636791113874961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5839819230147311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.913079517719401, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0562010924192204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7667684759436266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0727078131741754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.558094270366911, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.496450110458386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.339643093119801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9716764046587139, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9144315434208634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.889130783967313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23580741133010918, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.392016293333938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7749898231089503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1373480667117317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0429694394816487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.598388187500999, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6692284754997018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3865399598625674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6803290502232544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.294898164932092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16694081396840926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3530527005166149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.296067922426697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43641972313607225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.537821354504991, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31392205233289316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9009643608519585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6803290502232544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4562380908872974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.944502313098272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8858454578106674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31392205233289316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2128073932610124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8446661878939885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.733079546191613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14437273095685366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.203282220898302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8579279454399614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.484779362121196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6488068070368435, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.118348545494835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4748236194014334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.64240289637968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.229050034800065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5290352798663185, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.48291066665204974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3365667110717415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.003283823036576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.192561109527689, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6605705320979652, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.961252814707498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3667642757570657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6727926346945653, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.166418037930056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1212159280998915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31492160798512925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.65946946308508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1093157289881814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.2062541666513855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2545875370321458, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8057514961471295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5017448061519058, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.194042454824095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3604724269961985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2322566426645064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27403214156859457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4613492788721882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7848419174271614, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9303300201716042, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.56767798473855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03871193721530608, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.830911901251741, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5763316782284558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.223348393708795, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3290395240186696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31027974293432603, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8698752980666162, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9263541514808338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6165263513362427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1079223095402297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.050593404232009975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.478805248370642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.155702268430889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16694081396840926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.449222753879662, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5446124520492774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.961252814707498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13176775566090415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.94474353711122, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7339129521610346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9921132877323076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.763434851984478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.988468996015868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1093157289881814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6833205195551877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9952139579679828, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3267200510772663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7732041850323805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24009040936143183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45711244799912504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0638432120916268, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3792444979478808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.650283409681835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3625958011741204, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3087987821937337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.746512958285894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1761358170056644, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7575697097944962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17178596124501666, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40522316381736034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6483055976064644, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3920217744188004, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.6593664846470135, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8198254677369257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.38375671733609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.325323478230184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4562380908872974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1376248551199113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16694081396840926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.56767798473855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12048467416398739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.961252814707498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6068043197220296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.478985377007326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1079223095402297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3180439894043723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.877539562892403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.154242769481684, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5446124520492774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.208687642163332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19382543234311803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2686423063339016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38103978269037264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5999866623385582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5708984255776852, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4254344158016231, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30253113025060985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.40472554452606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19554530216233754, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6165263513362427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1079223095402297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3180439894043723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2205019350500701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5656704568332547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8436607198570762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8644240425307796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.961252814707498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7583055772179172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0224779571951137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6871627603221828, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5241478890213367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5964097365632774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.166418037930056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2686423063339016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4877109047280506, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.403035444386302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03814878271542943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3403573250327101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8145782693614196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.021920445759922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2854107738536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6655399163850635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.7606151645386108, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3763486843890952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.907612696767293, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.279498370095423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5399308551191497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2205019350500701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2876922931832022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11010813399826616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6811123436349569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.4418760220557125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10926944684557116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13832565326757065, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.970361029296945, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9522038514067919, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07045903545935489, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.022779015686473, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836202143571972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9997782320506001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.349428196919783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.046156141692372976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2592467589548766, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2928249597108489, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6125950371883556, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.203965215692678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5239907714292713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.77511149451769, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8576167614030181, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8230490310978451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9194341473701408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4570901678896807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19835084456437452, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8691197874360228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.007509052142087691, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4887019643040986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8347393871501845, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.752509402861145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04831172154839844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3315399070218469, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2941412284092297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6692284754997018, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31492160798512925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.298515174418479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03785411398623949, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.163108857040213, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7844890383580534, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1079223095402297, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1463713665632838, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2305318256641256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31492160798512925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.007401891526640059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6819810593431014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.38375671733609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7730700680182683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.587496216927498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4937867249908297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3185115659302467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6118440161588452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3403573250327101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.003283823036576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48652334503670974, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2950715045270413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24760313583152607, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.38375671733609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1436767284645596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3763486843890952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1926253332745043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372840250646745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5891397887925967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2205019350500701, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20256184073513195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6146969213891453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4979663960812184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8966310847797088, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8702315884969162, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5506657195704265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.9037046973105243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.466246978376037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.758773322853831, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31492160798512925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3989938375026007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.619080611490361, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.826437152782803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8163095842713026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8964091132218943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07243816880771034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2232134683412264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8540037610023515, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4274575990207222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.603316324383846, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8081180835682729, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9527982478189145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3044433904928106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6803290502232544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0281428165517428, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.070245853704591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.7800463829004185, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24776302694907149, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5932320367619024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05237975600189487, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5243411782420084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3556836777328545, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0772872223709244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4511971782283681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6314245033573247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8422526582831884, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15171747750961667, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4767300398514647, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25345092009886305, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6335838378353557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4403411662943457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22862483032203637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4770439070438427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3110694664406892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.046611920119497885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2374194595684784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8513862408897384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.982209908697842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.701212178812582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0858089334699237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9699307009503751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.560290522462238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.634694835433618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.651246352850528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7816547992389808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.147608594864223, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672369110044684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.151529426761107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 5.282619979669804, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.496888629021683, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4474384731312007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.727247866891882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6026912976517333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1952492087705745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.6367160358293034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6376327511728287, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30881777453592985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19462497621078145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.079075507806102, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5777317175108947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3542540885699812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7888632319056583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.897400307253618, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6967958534630263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4858811608511937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2681894630342071, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6243950978487094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2884814466033543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.337871992415352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1667161723162707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24608377492463296, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.544735193836877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9922805759854281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7726966879255551, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.16292961050911, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6244759766951364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.98649877291256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7491584609784308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7469269365241378, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.4772051372877724, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6078290892232925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1334020252215327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.01635638097277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8140404186391104, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5251140061990495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9761376740461546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0174134001657418, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3218221367218886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4471632753235866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2882768498383189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6292963692958108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0487966500140429, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6013199818304216, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8424794351114505, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9964434047446629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.214214971803301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21166269295474205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7839384584373182, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6057708145581484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.043235299375800285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.344215302378252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.651572109632286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3288970546810188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24537989364587892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8555689903856076, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2892938668764575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1999204535947907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23784823618422335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.241109849057279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.651572109632286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2123585486581596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17163137837467413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4046387635161086, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.51656273970839, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1999204535947907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
species:
  - id: 46
    best_fitness: 10
    last_improved: 36
    created: 25
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008]
    representative:
      id: 9903
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7689843540974264, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9403105682556788, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.5541808411225138, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.277296594804204, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2436449536584513, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.8110821636763257, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.054790796263779, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.44922338690911134, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7220469762832373, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7818847877500623, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.279665541150113, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7673555423493134, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2143120189466206, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.6091984954351826, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.529940118820083, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3063587019834977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3501109582420767, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6705523034128684, enabled: true}
  - id: 167
    best_fitness: 10
    last_improved: 92
    created: 90
    members: [10009, 10010, 10015, 10018, 10019, 10020, 10058]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2207475871328393, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9045014252422228, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.11911756973141774, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.9917935635427617, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.671773825939142, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6299191480170063, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.29142738061888157, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.7284161208780633, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.218264276367897, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.2104092152288874, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3444383871971042, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.096350642664088, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.16857284401133127, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.1553378806828274, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5345248178630624, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0781956469522798, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.9084522162370363, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0775884170700436, enabled: true}
  - id: 179
    best_fitness: 8.543453026948509
    last_improved: 98
    created: 96
    members: [10022, 10023, 10024, 10028, 10029, 10030, 10031, 10033, 10034, 10035, 10036, 10037, 10038, 10039]
    representative:
      id: 9956
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.43210606955771, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1597222078078997, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.626941792406328, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7580766518869853, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9478076108607579, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.01956579705209005, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.42773379857065863, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.403872117397344, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.34812707831419926, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.4384856169914695, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.29247231895575465, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0754341395189697, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.0790204558213945, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.058078189002412, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.921570425015579, enabled: true}
  - id: 181
    best_fitness: 9.884852518096102
    last_improved: 99
    created: 97
    members: [10012, 10017, 10021, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056]
    representative:
      id: 9967
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4683605109808662, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.747407240201369, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.7706401396978182, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.869933660718291, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11375249560116263, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.556671139763037, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.0136319229746098, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.07152482877918298, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.758364920563241, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.059331110946749, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.55071041919103, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.23398339286647285, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.0408764345985517, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9763329185316304, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5815826225028886, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.384066094835559, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 4.451294111124783, enabled: true}
  - id: 183
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10057, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6044200644682461, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.4383524941351893, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6570097167671687, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.56642026463833, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.20321914025233656, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7180564074286616, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6172915158706809, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.43796487859816025, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.6154597871402723, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.956522170256406, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.37741827774986425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5131347600880436, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4305861056434361, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3122607595729866, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8944646404610082, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.061571046513672, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5436427792131644, enabled: true}
  - id: 185
    best_fitness: 1.6261409282099613
    last_improved: 99
    created: 99
    members: [10011, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6347677616469356, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8798328361781329, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20625854831454404, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5410118437979742, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3804670044965388, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4543296865406552, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2786467141963302, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7957745395297118, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8625617479436016, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.19018590231380794, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.566253235982165, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8968400209602334, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9782457983723454, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8786576146232092, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6917286279671124, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3572791175363625, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.811134673320261, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.82304352171653, enabled: true}
  - id: 186
    best_fitness: 0.2960400847908875
    last_improved: 99
    created: 99
    members: [10098, 10099]
    representative:
      id: 9926
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.015500393185603, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.23784823618422335, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.241109849057279, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5679070781727229, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.651572109632286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.2123585486581596, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7338539580437211, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6822581596349817, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.52920845955422, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.24537989364587892, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.47820641660990093, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6807386546151935, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.51656273970839, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.10109086732827696, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7493628970226893, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28176672198875047, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.22840560359721068, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.1999204535947907, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.8404293307889468, enabled: true}
  - id: 187
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10013, 10014, 10016]
    representative:
      id: 10013
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7607743676042167, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0298262899032204, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.8700918002602893, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6134469395068884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.3684947669190706, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4783596529733785, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.44704891957479526, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2723370971319734, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4593720626740845, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.1416968101247016, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.7807769789418664, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.1579122263583725, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6355301370166846, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 5.193392561840768, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.14381171008774343, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5271529514278266, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.461718613885607, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7007234420057027, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.794141793397112, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 4.297138376507931, enabled: true}
  - id: 188
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10025, 10026, 10032]
    representative:
      id: 10025
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8425693399111296, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.036265225082412034, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.259324644393527, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.047124360366003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0555908880883145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.180941533587767, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6256493896803612, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.125917742453432, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2604351358525835, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4081909924685592, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.654655453410468, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05799388047183318, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.8848645226513625, enabled: true}
  - id: 189
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10027]
    representative:
      id: 10027
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0175558606969528, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3551086736705662, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.1485769875999505, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.056624801418996444, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.096950804098583, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5002786587538419, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.165461112276301, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5332369876677951, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.22104414968940833, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.880841339153808, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2505750324886836, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.1304574024785934, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2847066446928829, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.77380319764648, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1299167177581737, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6950404952766622, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.32002093704610113, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.23607662398562532, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.2500413814336215, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6221403415745148, enabled: true}
champion:
  fitness: 10
  generation: 8
  genome:
    id: 837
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
history:
  - [0, 1.7158645371489387, 0.019725492163839994, 0.17180918489269978, 0, 6, 4, 6, 20, 0]
  - [1, 1.7158645371489387, 0.020831635772363064, 0.1736889281513751, 0, 100, 7, 6, 20, 0]
  - [2, 4.787760034547451, 0.11260343905923265, 0.5896078463066625, 0, 204, 6, 6, 20, 0]
  - [3, 6.260495647215496, 0.23253549554110994, 0.8712287945668437, 0, 308, 2, 6, 20, 0]
  - [4, 6.260495647215496, 0.20784410659487032, 0.8447136320309129, 0, 400, 3, 6, 20, 0]
  - [5, 6.260495647215496, 0.24481795802065456, 0.9191629497429594, 0, 500, 5, 6, 20, 0]
  - [6, 6.260495647215496, 0.18775368440674053, 0.8109368710525598, 0, 600, 7, 6, 20, 0]
  - [7, 6.260495647215496, 0.41832612972777705, 1.1783799278692573, 0, 700, 6, 6, 20, 0]
  - [8, 10, 0.8656711288227548, 2.0648008935077358, 0, 837, 5, 6, 20.01, 0.01]
  - [9, 10, 0.7807744993993804, 1.9539777675744812, 0, 900, 3, 6, 20.09, 0.07]
  - [10, 10, 0.7501750434228547, 2.0126935869686986, 0, 1049, 5, 6, 20, 0]
  - [11, 10, 1.4084213416009612, 2.8663433403955514, 0, 1126, 6, 6, 20, 0]
  - [12, 10, 0.8215821680424078, 2.147212292289097, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 1.0814966515430648, 2.7134393583925647, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.0172267031085156, 2.0502509563559745, 0, 1400, 3, 6, 20, 0]
  - [15, 10, 1.029904991325862, 2.1842083098776053, 0, 1500, 3, 6, 20, 0]
  - [16, 10, 0.9647863631836845, 2.062556406649722, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.9497153109525729, 2.0098861681611218, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 1.0340095941045755, 2.1563479427705357, 0, 1825, 9, 6, 20, 0]
  - [19, 10, 1.7043509628156819, 3.1643467102705, 0, 1930, 9, 6, 20, 0]
  - [20, 10, 1.0746756766817935, 2.646339225047517, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1016615090548085, 2.5272860709676377, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.5469622300581969, 2.9963755423795675, 0, 2200, 4, 6, 20.01, 0.01]
  - [23, 10, 1.5101026192166775, 2.9633831820335628, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 1.054187856516902, 2.268272549266102, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 1.0607420708897137, 2.4898586898915362, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 1.1952815719468228, 2.640538019489402, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 1.3338005056206519, 2.9629614577201613, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.141964519515445, 2.7158146815987187, 0, 2800, 8, 6, 20, 0]
  - [29, 10, 1.60844947081184, 3.21497376377885, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.9725413279331275, 2.5566501586356116, 0, 3000, 7, 6, 20, 0]
  - [31, 10, 1.2304750787033898, 2.912438247709561, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.2426413734131951, 2.6658354071082937, 0, 3200, 10, 6, 20, 0]
  - [33, 10, 2.1409537414850197, 2.8677016803228317, 0, 3300, 5, 6, 20, 0]
  - [34, 10, 2.0420296110910754, 3.3412983407685117, 0, 3400, 4, 6, 20, 0]
  - [35, 10, 1.7674394359254502, 3.114760854528766, 0, 3500, 3, 6, 20, 0]
  - [36, 10, 1.7445284701323738, 2.821455665427379, 0, 3600, 5, 6, 20, 0]
  - [37, 10, 1.8566524267315807, 3.040564163874993, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 1.7224483641240391, 2.677513259032888, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.4335948166556989, 2.935511525459372, 0, 3900, 6, 6, 20, 0]
  - [40, 10, 1.4101504020887417, 2.7049826626165476, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.0791014182046665, 3.2226450016600277, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 2.0234973531763654, 3.252389426348878, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.8960468005576916, 3.502072854352267, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 1.7856204812307228, 3.347664713163757, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 2.5311641382835446, 3.8132725195240824, 0, 4500, 8, 6, 20, 0]
  - [46, 10, 1.8925004819819398, 3.291517157523974, 0, 4600, 11, 6, 20, 0]
  - [47, 10, 2.210780013805357, 3.6291124619161605, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.3990739206772114, 2.9838081494963404, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.587582569468737, 2.9184310615584135, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 1.387122014340737, 2.860188665450261, 0, 5000, 7, 6, 20, 0]
  - [51, 10, 1.2050464315759775, 2.738205937847469, 0, 5100, 10, 6, 20, 0]
  - [52, 10, 1.4253549010896647, 2.9472654276358163, 0, 5200, 8, 6, 20.01, 0.01]
  - [53, 10, 1.3542242723897868, 2.627784516781025, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 1.805176389352054, 3.042830033700103, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 2.1600228944199626, 3.406632842056355, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 1.7994857445291583, 3.1554026701825055, 0, 5600, 6, 6, 20, 0]
  - [57, 10, 1.7782374112729658, 2.889468834143719, 0, 5700, 6, 6, 20, 0]
  - [58, 10, 1.6118011070510925, 3.0576353431248244, 0, 5800, 4, 6, 20, 0]
  - [59, 10, 2.3774144584213066, 3.5745935347469304, 0, 5900, 6, 6, 20, 0]
  - [60, 10, 1.4872971746085588, 2.951932039682559, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 1.9854171100073363, 3.1086253699225503, 0, 6100, 6, 6, 20, 0]
  - [62, 10, 1.5648316798014192, 2.773540788027165, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 1.1212943292315303, 2.431736356339423, 0, 6300, 10, 6, 20, 0]
  - [64, 10, 1.5210807112174036, 2.734585132334217, 0, 6400, 10, 6, 20, 0]
  - [65, 10, 1.8297749194390465, 3.0636646596534103, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.8101634635007653, 2.853000690143009, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.068700287098867, 3.332333137900587, 0, 6700, 6, 6, 20, 0]
  - [68, 10, 1.5379977414972734, 3.0857477192541096, 0, 6800, 5, 6, 20, 0]
  - [69, 10, 1.906117454902841, 3.320954706399779, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.6992415670518444, 3.3060448439100574, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.6276162802350316, 2.994105443597625, 0, 7100, 9, 6, 20, 0]
  - [72, 10, 1.7651969954307334, 2.9368716293543637, 0, 7200, 9, 6, 20.01, 0.01]
  - [73, 10, 1.8245894995310366, 3.2768857215948244, 0, 7300, 8, 6, 20, 0]
  - [74, 10, 1.2629298587676645, 2.6871947999104027, 0, 7400, 6, 6, 20, 0]
  - [75, 10, 1.5763427513389667, 2.8679077571953773, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.8024542243150607, 2.743087647386897, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 1.7093975255304639, 2.851154572950475, 0, 7700, 6, 6, 20.01, 0.01]
  - [78, 10, 1.4600099312998898, 2.791960900907367, 0, 7800, 8, 6, 20, 0]
  - [79, 10, 1.6990200068749564, 3.0980206263214902, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 1.9143826565149182, 3.177861271762524, 0, 8000, 8, 6, 20, 0]
  - [81, 10, 1.287493264560534, 2.7277441410167245, 0, 8100, 7, 6, 20, 0]
  - [82, 10, 1.6626804342508954, 2.9611431235208787, 0, 8200, 9, 6, 20, 0]
  - [83, 10, 1.5358054836290254, 2.962728731506539, 0, 8300, 8, 6, 20, 0]
  - [84, 10, 2.1531102239133513, 3.0897547911159164, 0, 8400, 7, 6, 20, 0]
  - [85, 10, 1.706252832974284, 3.212676855022346, 0, 8500, 9, 6, 20, 0]
  - [86, 10, 2.155945262261567, 3.255913021811153, 0, 8600, 9, 6, 20, 0]
  - [87, 10, 1.8113891055807825, 3.088886184444795, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 1.9831173530212742, 3.222611696718831, 0, 8800, 7, 6, 20, 0]
  - [89, 10, 1.579833648327221, 2.9066720040864356, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 1.3482708525786173, 2.7470188277579863, 0, 9000, 9, 6, 20, 0]
  - [91, 10, 2.2452166010595733, 3.3806450790594207, 0, 9100, 7, 6, 20, 0]
  - [92, 10, 1.8630104062422603, 3.1234001303187644, 0, 9200, 5, 6, 20, 0]
  - [93, 10, 1.7329074012549786, 2.728965752041952, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.5964980067496943, 2.7607930680607717, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 1.3169129523985275, 2.7968266488926776, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 1.800388490710737, 3.0847742655224195, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 1.3437247130400507, 2.816716037069828, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.0383971932279483, 2.46343303864638, 0, 9800, 7, 6, 20, 0]
  - [99, 10, 2.1398565668944642, 2.9902009029278807, 0, 9900, 7, 6, 20, 0]
# checksum fnv1a64 023715745fde46eb
