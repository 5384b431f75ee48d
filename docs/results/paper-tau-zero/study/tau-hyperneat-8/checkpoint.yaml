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

rng: 2583361919493540279 1739334279235064158 6996067659268614895 15365060200187019914 15072556440598372521 14643088222851633685 10861064110914314819 17002778328545169044 17807822874284831371 10488289109838021290 12475942800529406080 5533466321903795497 6745950460166871567 1256757650562320179 4305019413053500063 6701518624700500130 1576707974845347216 11473665748899640293 15865524353982147965 8936324052657479936 1204602311953795435 15598613049915193426 14683059172829372721 10164494827801295080 5779262978492442137 5211900057975583913 3872775580399749487 9255165142108959944 11954080278630015443 1987167184088756252 13459631250538790788 9526223931156670972 8489328180791046041 13045516572178911813 6534390168114845563 11824186092185438946 9269683286647722476 420713821304282439 4259631173437883663 11275255882853722263 16272262759597973160 18109523737207779783 17901509922781047862 11942345453412189099 9180681431607628060 2201132512081063675 6874075317194326869 10982073899304351476 15515221684448104037 12905373341644678312 16337805256557329727 6224708949660800598 7624514110793280403 14519868452997405633 12174508676099420215 5284070646605333337 2020617582041764061 5950022994101462508 6056985776018731781 4641538332666040064 7488802290112369565 697873711917079455 14643552432234829474 8742866331746757157 12532464333748281393 11826190607193736107 13609259747401785171 15196752926016966051 17239102366530376667 18167187657368919846 13255617311101444068 1601139664836604187 14735937991687387404 11198245345513140022 3358205664350720206 17558162591720435368 8568613339791583545 6986442138968946272 10034989974785331471 10982574319255840073 4440862183211076033 8191333515706348983 6665580655684133260 10236697420785910129 16819261721900300561 2664935866270259893 10258234355351890911 1863229215988489878 10254665146238483898 6960293294965172845 2197672906089384738 7563684937105183980 2974505469617626572 5456600796898746910 17474146720867819654 7777485061710302654 10542176436886661061 8683956402685881529 13040053204211306165 521768931528707542 16473583107980968120 14896680037994275356 10015532157080368126 564411100535282855 8428627403356505966 16224635741797917081 6568325837243317892 1575565998873418352 113184405948320467 1913549663863162379 867986781163990732 7760391481963925921 9970081158438569517 9339992813348143329 10279452944925372567 13379896522820671077 17161748112793707777 7940833464114759684 17851393240908302239 7846821330044677987 12432165654965055515 14097777940670664068 1390304426483884585 2142426746195380797 12438322159320417500 2031671777242460152 335446320030560347 1912810376098050189 10311121453671629826 12601057944082243039 12334587903864968475 11603502516464345179 6238255136164084602 16905377617033343132 13222884236288570332 10631205202563708472 16128410455746732549 8339959654614509310 14333719039479547914 12304811787091497394 3989096581508850728 6071615865376763649 3533953376437734189 5077461490584170621 14451776593700544224 5523549120170113101 14692003005109113730 16047466504125743677 7063126471174487023 3054978942641714915 4724187478529691539 12686795809030521822 16832097740748778015 7392276462329576490 11025875955270226129 8971814646191910673 6451803904377313233 13273644238356139639 11031954084930024799 645771200583963499 5148605916130753174 17446493795317214658 14014180109310487625 13718856565560032599 17509749830119493081 2301826220909232881 9415532892436149357 2724304212363951585 16858282253004961866 16796660328342585733 11211865063944508908 734477519097290239 2819789005416248050 5422749745507177214 10244530612607851929 17328007496039838252 10000621133513681798 14933782013746808241 10554681386656220680 2897151605101801434 5325828870790134232 10985805594655590827 6147758546035870657 7742732548561265388 4445149911125289646 18333043333585873010 16414941465460313460 13486989809835273226 11586068645499762554 3873038833198735893 261986821558842794 10748863153140789021 6589535020492176987 6158802430397315245 16377084459367196924 834359734752153706 9702697731456474835 5829800428601385683 17067775546589562528 4894876688365289808 1288871885581517614 4476248525495913047 8301439971440334512 1381474066555419263 3926044974027463054 14928763961897433545 4549712193243359047 9306590590800240345 5081445317323198505 1272024269807937760 17532924776888305796 1492480621606549407 10941149124391247822 14161765343884641431 2035031274749241750 10734836519247891461 4090004309534806567 12791615824150855966 10678241903788828700 14923396322070498680 7900206995280097432 2777792836281011873 5738330258519495325 812115800563153133 4338107309165769844 6121437165909207342 301092984643741984 11893889137337144778 15937673534711367134 4131592412146369414 2054865559603472124 1434449434782256202 18041996702620837251 8485847094512357144 16936105223628704223 12342498503050542110 11421932789334935293 2639089621954943957 10209274414635527880 3221669308311844804 16244531405610830893 11571233183087804902 1815346581509904446 1412796643052377699 6480053280589252882 14877124668996763186 13503555519931809643 17569399724253409341 5375522908249057340 10822861098801765176 9373338411568236867 3788011065775042104 8273537741408817451 4709522312305544855 1304029010074811772 5254770072916625218 10876170605840979785 5138356346158428261 4146887551311963528 4604465771258986111 11759812562830083764 9661372512955406188 2612488164693232929 9195030560167540105 1931376653322709945 9743562130075524651 14242940476104696117 7021510019896063780 8202675314988686695 11178386777655617506 15777028213712867736 16376485191069771746 969568096838157395 10024888052652022694 6758102432611842750 6787470716103221281 6325504996302385485 9271654657988217566 8965330472268367770 6367451375460903046 3801599981725376100 13042523214730086279 13754883666527564493 14415627273026952814 13327703889966446884 4866191938945831005 12842257575678260205 10021020687661334480 16347794525674215150 6111042816728932658 4557978202152573969 10865627001580551035 10772577456831330450 8660467343795969678 11330091009107739940 11276383407249539771 17703547383264772357 4106194167253351193 1046592554053889262 17641824775421423335 9534463997864141651 8144302120989538176 12220280028629137635 7569667665061605297 12301872456993006469 5097306363385256164 16378860684072233248 8825707352263076898 1748849499849784225 3026363288159778223 14974860006665295164 9458451927392842275 190
next_genome_id: 10100
next_species_id: 126
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 6, 21], [10, 6, 23]]
  splits: [[3, 6, 9], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0699210161177048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3660989691150127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2376179362662486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9895074069121529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8193360120808695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.378303755373825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5640920643286085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8716462608184097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3237463188997254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6323668057120854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7284729300254702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.28413046617653204, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3261146159461163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9739135362112097, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4484248597027665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.49711907929329713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1166373598281446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6747990659852661, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7986491871421197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.311180853291643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9540180624379602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04050345492600782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.0909420955316187, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6700820213055872, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7239622179508367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11891937260384326, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9028843888586711, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9895074069121529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0923953228560976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3027748872568767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3237463188997254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6323668057120854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.676556670116958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3878850956946125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23376102458334294, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9468260159990374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6161733991929091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9460521064563523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5411838645015985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8555348363275163, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0803763527139054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8708760019753788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9219973717259533, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1172380726809964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8263908019597227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2991106686542718, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.25139263414409, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7661850921668989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6705205860979913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.378303755373825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4758699996310982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6323668057120854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7284729300254702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1029737097337227, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4814635586369941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6797372592488862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2375963331421891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2190643819838103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0654995187166534, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7415564077824577, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.388544986019413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8590194479863962, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176330045549377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9941199340113938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.531499052282658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8431480224241285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5680780209648222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.378303755373825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6930998758969458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0347382977322044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26645339497391063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9828881600888835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1583376802537384, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3261146159461163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4480032064915196, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.157890252907412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.29286690427349904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7661850921668989, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9895074069121529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1821149325827676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.378303755373825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.470311957676967, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3237463188997254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.34379524736340994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06437323337505892, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6323668057120854, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4374822542408895, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0527261110520718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4028016194019854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.470960681202309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4577333254264986, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.634987717874083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07168843427577853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.706032439881842, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6825235061410322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.124346958585999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4980677512061433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9545023267965245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0163598605812454, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04050345492600782, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0971016350211854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6059396208078318, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.356844177014879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6163768151961155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.038789624282824064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11891937260384326, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.144908362709937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5758721177113701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.19128109526700826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39444548448766636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.60025964245642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5072289954117974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.832059628930744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2657646438937329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6322536424130452, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8223357789366733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4378684973849398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23610459382441107, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10538321746473844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16488079479792372, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7319332977093109, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2712498470243622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3978942232230287, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29094806674529816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1750198848118611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9439009795220343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.2749118068653194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5758721177113701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0218136262660211, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6230150625883893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17711440498057024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7648180845968195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5505976302014473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05351094927363487, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8909895685300144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7123480345294984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.960783431357206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3017388436949493, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4077861306835184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.102644861823122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.9123887042278582, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7430676298182226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.56116034011815, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2712498470243622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4835457573287212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.34939613185500096, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28647642908800663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6242231650657755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4357704709557509, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8864077668163164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7231120337407135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7402299443232028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9339599792377965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6755000863000167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05860618062952405, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4033719536037299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5166498096398915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8296864667601982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.08631145516477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9456957540674384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7359665794334451, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28138688951847746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5686978586737047, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6215765426647402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05271825312362399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8800557158502493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947023041735888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1393525103551467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31190514095726524, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9456957540674384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2582687454844437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9987178473462781, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3567908640818711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.025276871254560018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6224408160436885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6215765426647402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29486813608653106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7106403968817896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3438217979909908, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2722601624218157, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6722367648063076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4187560198682434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9456957540674384, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11975271298940704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2582687454844437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6130934882502057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.46947386126912716, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7074016182434709, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05271825312362399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.26557597968333013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9411726417718254, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6088068157699471, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.38626508353754363, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8347519651534117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7402299443232028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8040885690952946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9339599792377965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2720954142707977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.379229963025972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2870892740011999, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8296864667601982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9710642107936938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18065679166559728, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.623905155149144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9476477505834486, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2850358087488334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3085354309194695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3875717332487628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3717709081844476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5207543503366265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4187560198682434, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8864077668163164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.718964588819158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3618948999149034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6774241954025232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9339599792377965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3471723463696911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33238376477064874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12307994833643576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05271825312362399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8296864667601982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9285166886674796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3102468777798364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.619920456675039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17377067289191794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.687587010309665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08895975858076355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1247581378882754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9498399925277037, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0872148165343651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.307111286284711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07580153468481005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12517919685076595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7015817040806973, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.43349767003409, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.40367901272126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.911442589815165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9011013776393167, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.4584894338537495, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5207543503366265, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19910596817922435, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9147432379487204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17646539757933172, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9592649081244647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.884375470277263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.614911902516519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.294827780697283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.179748303407463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9431364933648676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03843607049311111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3875717332487628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3717709081844476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.621485389578642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.55510407619447, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.666934435804027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.975224566341793, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0510283716694517, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45642021732377147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36138457022539994, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.09851234865673167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4733848410367152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9186046747470663, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4706985155000267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.244528098458052, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8864077668163164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8554527995217491, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.397494819663617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09197161239204255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9339599792377965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.83058590022119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10886608653396096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9014196709470448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5081018457692361, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9944915715104528, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.037709844078646, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.024654452432578466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9992803371188417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3118394252260248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1916710944646853, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18560667228122774, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1446927268186564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.400492145838648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.673718697282226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.319149748852851, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.33631544758437415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4559779582143992, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028633178306228746, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7786638044284053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8086321258965156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.48567839485962017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7093528202725923, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9208760800919626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2052711586532157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.286646237027434, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.361025507318641, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2611809488567808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1716653549937734, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3430955118645747, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5323413325953226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5678562768836588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2484302428500954, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4206225208089724, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9059840464868375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6106945772250711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.792097987758313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8661362470850393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5640679463609914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.83671085685405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.376648219959579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0440798224627614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.834392256315996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1427411261068783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18348519662015503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5533430602423064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20988462133841712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0317497533015088, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09454698819203133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.258031898861865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5317400911738537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40574023389737063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5793606271853105, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3538868246929178, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.48863954243387053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5541255409547743, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3048037326913686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9384693501344812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.312984272206365, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.308798201251502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9236356443092018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8086455821931485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8228745652996456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4335012183595075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.316784694215293, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.018317591087689267, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7478147121301462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20727009724516732, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5173604981470112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8382693908331516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10200363411657232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.02826574829305528, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9521625519119952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1744264172223975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6709573779079776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5509822160670903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.286136436581882, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.366599267387567, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6068702013875258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.19638726438625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.449239552109022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4618500408759967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.256620084909192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7168299732648906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.35620869392572896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1148932496835284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4442127811867076, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8479240367690886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10182324561004519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.247732374261844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9041844813145166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.904247252313233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1767683703446303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6284287628491696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2038460020285144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40631656490798984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25546921918843274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1355029561189658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2421488771700377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6441540894444, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7719040151405524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.085070298419208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3906475218117627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7949788887505145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.707731475653911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7007680834198919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9732087578318054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6893702794980574, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0217744526195283, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9601701573916153, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26357416246321563, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2621672458472961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3089018821793528, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.862478055691976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6254894936964169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6939732585980926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7165684404687473, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.678321894037313, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07796211056410018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43974022888455544, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6398200119234363, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6231716036144408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3112483015063656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7325036193160925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0103086280661866, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10982761503403451, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2021386862258048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.363302816130097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.02879960741450048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2509697185042069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6450852405335193, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5773857993328986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21434939338980544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2659100294593205, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08407770937237924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24519891675305028, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.057273575971789, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.063459894808073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.020250465415902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.409477165915108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49627587055781763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.633089687357429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1380509325662578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5156893861366245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.007244981312312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5376272716664725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.859618544111889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5251243853160835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5335115640608029, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7402066422771574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2824303737506868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.956997828077915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0257373841755502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.631113652602413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7315228475937783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.511521535848305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.835527422740258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34798721514264663, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8336528966212243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.512608346479563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5303056612000678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07919137222746048, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5712123740306656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4041679170373609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6029564837993773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38207968650170965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7164913753495632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20533209490020637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.954912868782174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.529028587209574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5539451766179876, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.4504866487549197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16587262083614307, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05796814655441751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3707640620346684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8752181089918155, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.026118308322566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2313275343203306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0455767654604646, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.405695845762092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2826782490296236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9150772043427982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3627349630698717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7109455892927454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2732375957839206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9979812078545396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2696993703675243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8655570822640459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06328348759062774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.057659769839867425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1177980334503141, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2448213418365572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3763462496904957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0848826234178017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.37461007248788825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6463146176402537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0665777110911776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2098711290537363, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4299930134336516, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3262500642481665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44494581306062386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8085900769240122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9584785098240416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9254803620302514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7422939842310771, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.083061058997129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0748720977425374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8028143538739718, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11648887186427843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9584785098240416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1372885164837467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00873628875840704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.600512009705573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2691622106956275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9294441522127288, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2029445045994922, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2687037890973662, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0488512569963744, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.601363385234449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.093559133754348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9584785098240416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7243517027429656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.20058619449705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46203202713373503, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5320386221090887, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8502124050892268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3040310324928308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.789112337670352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.767072430619955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00873628875840704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3226337351445467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03379336433299668, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4376863386997679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17949430714165404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8502124050892268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9942159196051663, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0058869549052614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16060027244903474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6915403681852275, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7243517027429656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5442864489907773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3196202704460422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2294925313390339, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6893519823107934, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6504656153816868, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6925735166128559, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.232050372250916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5263591767902803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7164994872348174, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3372769788048602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2448213418365572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7457259615872796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7609806841162878, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.070769739377475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5610899318752076, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7243517027429656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2661712843705826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0614396949127403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0947422045966335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8248416630227375, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17219206172427537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7457008288982157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.35809187253812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19685428606817124, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1138111188394269, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.722334659139749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7243517027429656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2661712843705826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11807173549454975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8502124050892268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3098833765786733, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.3944271334941654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.013476224163415068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2696408007767017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8337024400344486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2448213418365572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1104973334584232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2691622106956275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17949430714165404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.496407779238742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3763462496904957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.835081611817273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0194701649572058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09272474152456134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6753876914186603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.601363385234449, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.8406627603168575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8175067262841322, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5412319214866319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.486865857053962, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7351301641044995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.225309671072227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2661712843705826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3226337351445467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7648860671678581, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8502124050892268, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9290326835454741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3678933888567129, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3504626370887647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3110900365621685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13460035509900312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7440980212840378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2661712843705826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2163720224908647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9973103138206315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.061573825209285005, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6621876482595022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3763462496904957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31907983443996046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.017311658401534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4709971453586288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.862933912981315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20663402773318088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7366441920779816, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7192452915053887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6301966755892883, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.048478364974114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.40513446844562706, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3763462496904957, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4604408933159534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9362244625487197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11648887186427843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4032634324941937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8776766565999956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00873628875840704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.600512009705573, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2691622106956275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5342956912966579, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17949430714165404, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.496407779238742, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6601904221033974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4526557739468764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8898507425018203, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1797343437699599, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.004751333049352491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27652942866363056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7882958771919779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13975427201505625, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5935652831241143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12070041186010216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03117805675793195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4278511095005655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.852197501029167, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.015392043099267338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5935652831241143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31010457004645625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20428374684490946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.229560927521228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.003895522347098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9942060360698517, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.525308419216902, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.627357045400065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.483556899294372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0193527239615086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6040748168086336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9213026247652919, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39013357986593733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05939136852822591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03578605476190023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.527741659831038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9821205140423384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9145253420193253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3500661909816176, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4646187721566308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14368432468213088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4779563651874652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.354104351723156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.04508528990885119, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7092656951313376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3554921741475445, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.299684545240112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8898507425018203, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.595094994887555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2672823671317267, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0849501432750572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8041866265493729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03425413253627452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5935652831241143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5059984363015075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4040695528368923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0886349560678652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.632419372096494, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.21992238393711006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7566525890052959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.549749365565805, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6580977887336406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.946493112228168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.358932858713207, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.932307116328329, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13216198311351213, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6409577555613437, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8898507425018203, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6253075761213314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8523022602893099, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9365279854025266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03117805675793195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.943833118361701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25389548938637063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7070157572738442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.367945124634205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5343833572175974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5935652831241143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15837358699166074, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9688004669156992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8618549594891116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9191267699025321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16358475185259092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.976283293764797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18431397000664496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31439624292679536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2572406041498705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8898507425018203, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5357511235677808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8034958512732299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4574339398896115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21866936420285116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.504581670616919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4017181882157972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03117805675793195, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.597629163624354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8787802925230013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5994575424176392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.445078723007786, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7846419416700385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.059630583106252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9387770091243879, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.41311602187927376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8331761497289856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10311475367038936, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8478736967988072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7671646237806073, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.846416811936315, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10961977549843577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.043295477871256, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9989575129953694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2482153359246817, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08460791991427667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23261848480585237, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.6472562381128524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13419036019899244, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7303400882252968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9519457834990821, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.33114420033935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.549984802733328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.24559526723677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.352973169853976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17775333850565633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9514504623395519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6075229629597083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6446522631116842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1608757102583622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8614184857891253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3851484598497685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8215691181459703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06145927845382304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.049782174384453426, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7130223011637947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.6876591442126563, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9180887829261848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1848272699431028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6657979983147881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.607182730182362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5995310672593674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09970444767503939, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3291793323509398, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004794157852248793, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45309507370462887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24649046908263256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5222990062581558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3055961017092014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9176508307772009, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12843382714157126, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.44086568106019286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.604625058180188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3862108316743562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0052540400821723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6446933125423252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02370682099618455, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3083223148662513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39242632593803795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9086565461663179, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0408438056780906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47412206406169966, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.739489701998349, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.318773373796577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05679204761583173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0473761953233978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9703689017644417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8109545538589276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6990903006020733, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.556110442681577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5972605421212054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5546483438870379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4915415522017921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8483229043875904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9281127019520338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7527910041354504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8794409157309044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9207925981939378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4419188535993359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.40962596250057226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28168292377339477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.74513309296301, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04033917034079204, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.058723779017891664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.287573160365984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09367057990205208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.39046451561429585, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0640100208567898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6600758083287042, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.117327049190719, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42509980346201437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.020612693014468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.47108649957575643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25671981713968584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9770796197868725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1776672913797706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3567057778157467, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17301745255969192, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1073433717847223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4107990492026925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8107821282931906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.62789617743172, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1011774306531192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1660442535564177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4672274639993393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9365376146921066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6909114298668205, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2255083671268061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7937147430825142, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09769117899695767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4982202268093887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1011774306531192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3423462519968217, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.221298782137133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8907342910219433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.629347075786241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.329882877341402, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9819135319774146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3732170736563285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6580258784822496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2546290700509397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.279253707853767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7374678757741697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06837354378893279, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37884216251504965, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0611760750090287, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3532442472848648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.115792327515632, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33592972576455704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0878418671074939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4705899688349339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19285633465828889, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 20
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.17016066057720636, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.626323850515924, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.4698448415332335, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.14691302766042122, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5520215976908284, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20895670663634525, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9216210396839688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.103596275156486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.96769123462395, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.812994099972134, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.377928694934974, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.34780028316903683, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.9973881001514406, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8909003165021455, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9969716913534831, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6411154272658707, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.218834808404055, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6240906030851066, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5122453818995497, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.12351830816814607, enabled: true}
  - id: 75
    best_fitness: 10
    last_improved: 90
    created: 58
    members: [10011, 10012, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10023, 10024, 10025, 10026, 10074]
    representative:
      id: 9975
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7360901492188068, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8913227260711776, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2863901968948879, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.3358697215349671, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5943482249857506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.019921779018573116, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7710512360447096, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.274783685645523, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3940157458327089, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1897715934672008, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4367136255132316, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9268642142729359, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2131873900631518, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.1933055581812435, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5435969910430601, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5615481050293454, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4880531621605917, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.293307142868944, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.09678673304679308, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 88
    created: 85
    members: [10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1558318101178584, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5017162138076836, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2629996690506045, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6406724876711976, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0110087866309976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2733207613503402, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.253762253710917, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.15075950319740872, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9810145398589645, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8972204904255625, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3133822162816577, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.2777807468695654, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9563444979065258, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2802720585011177, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4020818247539788, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8397811399161674, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.248157225526321, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.594687215407452, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5344182742955899, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3069495002884177, enabled: true}
  - id: 113
    best_fitness: 10
    last_improved: 97
    created: 88
    members: [10055, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.432270156238987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.02649820588224805, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6914027519530492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.714650915348884, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9680027330719327, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7215925347451315, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8113001133379917, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.3071527725624357, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.07629976506421, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8499934924539725, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8174200263385181, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5739056279121664, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7549450778107685, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2063492401857481, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7317516243445052, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.947530269179934, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9468546006201934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2146690026352431, enabled: true}
  - id: 115
    best_fitness: 8.002244892333254
    last_improved: 94
    created: 92
    members: [10071, 10072, 10073, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9960
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.083796530142125, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5185752358164168, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5402715141447028, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.15122137751599696, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5315498951522366, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9242027678876735, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8174224873467162, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9202826152313963, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.694695495492725, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4783250884921805, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.032649478367347995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4399061059723768, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2945123464582101, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.4052813560202515, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.8571704428396316, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.5781919320328335, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.842035822524472, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2821547413157446, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.357764082141966, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7713716465149149, enabled: true}
  - id: 123
    best_fitness: 3.2706011646669957
    last_improved: 99
    created: 99
    members: [10010, 10013, 10022, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7975366997173262, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8807747413641427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7153908846046346, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.6109997059614485, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5382315211747133, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3079212685597983, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.330683642515343, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8448946892945195, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6761196217703981, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5536983561950349, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.20894238437993828, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.645916095281608, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.307854684674032, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.7329650336175026, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.9098495783700162, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5259215542620965, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7074948122480829, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4013593800801523, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26061878000907557, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6327778786155259, enabled: true}
  - id: 124
    best_fitness: 1.056933518547762
    last_improved: 99
    created: 99
    members: [10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9948
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4532327227516448, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8059774501677026, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.711635174866432, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.5308443492569903, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0375238415087487, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.00942196165137088, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.1011774306531192, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.9069417346998327, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9276553095762345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3029574634815055, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9819422882753077, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0571161077437639, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6757959830324791, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.08345514907171794, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.1330091297729186, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8245275708802728, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8871292965227223, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
  - id: 125
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10056]
    representative:
      id: 10056
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.5882251406289698, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.23529984419430364, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.5712729497644395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.3394951110295463, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.0848826234178017, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.538708627294666, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.37461007248788825, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.6463146176402537, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.0665777110911776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2098711290537363, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.4299930134336516, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0286889032870385, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3328707128337636, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5365201621870743, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.3262500642481665, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.44494581306062386, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8085900769240122, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.4203840276606656, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7764165575215054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4874437125880686, enabled: true}
champion:
  fitness: 10
  generation: 7
  genome:
    id: 754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37420563440534343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5320559631686548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9013666618025191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8462241067442124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9429476980624938, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8250138575037524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1375309287032205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173902090707208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1489185333780614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7380063189208257, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3008980360932956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36986805844258813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8901353438588369, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4059874868537392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1742324192383066, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09409097650341203, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8339973771584268, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.545498358197886, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05262736796866305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5817994322336484, enabled: true}
history:
  - [0, 0.6056562956385017, 0.011343330960265591, 0.07912903149152113, 0, 17, 3, 6, 20, 0]
  - [1, 2.383029846888566, 0.03047790643156237, 0.24400808893141207, 0, 120, 5, 6, 20, 0]
  - [2, 7.949981850251241, 0.12411387791590198, 0.8292650974426159, 0, 238, 9, 6, 20, 0]
  - [3, 7.949981850251241, 0.31592843472340787, 1.1490914699383032, 0, 300, 6, 6, 20, 0]
  - [4, 7.949981850251241, 0.3683868184566961, 1.049640289112042, 0, 400, 5, 6, 20, 0]
  - [5, 8.375803246125079, 0.7108204296713196, 1.618380108323298, 0, 569, 7, 6, 20, 0]
  - [6, 9.941775568584704, 1.330737255583151, 2.330206349729627, 0, 618, 7, 6, 20, 0]
  - [7, 10, 1.2373711740235087, 2.3149224203345984, 0, 754, 7, 6, 20, 0]
  - [8, 10, 1.3528451932229293, 2.2989045627724005, 0, 819, 10, 6, 20, 0]
  - [9, 10, 1.305642462018635, 2.380667876521373, 0, 906, 7, 6, 20, 0]
  - [10, 10, 1.5337208855290962, 2.43282335611451, 0, 1018, 9, 6, 20, 0]
  - [11, 10, 1.517347195560626, 2.3938688529013654, 0, 1103, 8, 6, 20, 0]
  - [12, 10, 1.384925335554099, 2.319957748804451, 0, 1206, 8, 6, 20, 0]
  - [13, 10, 1.4100927421125204, 2.4349313440066593, 0, 1313, 8, 6, 20, 0]
  - [14, 10, 1.679927679344334, 2.5131250607578854, 0, 1425, 7, 6, 20, 0]
  - [15, 10, 1.8917430685014778, 2.9908520121373674, 0, 1508, 7, 6, 20, 0]
  - [16, 10, 1.9113203720326084, 2.9716135557494536, 0, 1617, 8, 6, 20, 0]
  - [17, 10, 2.080889976908941, 2.9598432428704298, 0, 1721, 10, 6, 20, 0]
  - [18, 10, 1.7645251701512918, 2.934796950002587, 0, 1809, 9, 6, 20, 0]
  - [19, 10, 2.0874783792374396, 2.9987315995388015, 0, 1917, 9, 6, 20, 0]
  - [20, 10, 1.814049068981456, 2.7798242586171082, 0, 2006, 9, 6, 20, 0]
  - [21, 10, 2.205206683043357, 3.202727266217841, 0, 2100, 8, 6, 20, 0]
  - [22, 10, 1.8692615025405122, 2.888142610088998, 0, 2200, 8, 6, 20, 0]
  - [23, 10, 1.440889389485618, 2.6263380104996026, 0, 2300, 7, 6, 20, 0]
  - [24, 10, 1.5916723306816527, 2.7325472744075876, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 1.432473525374181, 2.647771474411565, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 1.7086465205091914, 2.863891972058367, 0, 2600, 7, 6, 20.01, 0.01]
  - [27, 10, 1.9362227391674676, 3.0712490724670327, 0, 2700, 8, 6, 20, 0]
  - [28, 10, 1.5910438537364247, 2.8974460991196196, 0, 2800, 10, 6, 20, 0]
  - [29, 10, 2.223386838311538, 3.325223339277341, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 2.1906986690744623, 3.085879758662196, 0, 3000, 9, 6, 20, 0]
  - [31, 10, 2.3165306931057508, 3.0503245824096132, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 2.27613234819781, 3.2423960666178417, 0, 3214, 9, 6, 20, 0]
  - [33, 10, 2.102053860566156, 3.027766665313465, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 2.167138332430686, 3.0220949050836796, 0, 3401, 11, 6, 20, 0]
  - [35, 10, 2.196472510711844, 3.1720759247678756, 0, 3500, 10, 6, 20, 0]
  - [36, 10, 2.633445316729979, 3.468047527127684, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 2.5883100134679125, 3.407080750982874, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 2.2255282775504255, 3.179918067655003, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 2.137243645391248, 3.302164555037428, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.3847306777331285, 3.2170670479202603, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 2.032416257625057, 3.0270052952257864, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 1.660563760468985, 2.8897637632701367, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 1.5339800415521725, 2.7009137101732836, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 2.1362908365869226, 3.123236217251371, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.3958818825645056, 2.497631933974579, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.6310616398418685, 2.8291457805344304, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 2.1537234386948665, 3.3953125546466003, 0, 4700, 5, 6, 20, 0]
  - [48, 10, 1.9146576480679385, 3.262031708986289, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 1.9802940027435767, 3.1098067770721864, 0, 4900, 4, 6, 20, 0]
  - [50, 10, 2.1470814054918845, 3.1191950689712904, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.5102611719803027, 2.894501941803769, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.6635450401350713, 2.8664087507516167, 0, 5200, 4, 6, 20, 0]
  - [53, 10, 1.9317814400879711, 3.2487879544306577, 0, 5300, 5, 6, 20, 0]
  - [54, 10, 1.9491451971869034, 3.0305580999878137, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.8475527439454407, 3.047253832040535, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 1.931072122211663, 2.9566682344430633, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 1.5929204331326579, 2.7540788232233866, 0, 5700, 8, 6, 20, 0]
  - [58, 10, 2.1690373458660175, 3.1602326727158654, 0, 5800, 9, 6, 20, 0]
  - [59, 10, 2.2759745854536617, 3.2305201007391346, 0, 5900, 7, 6, 20, 0]
  - [60, 10, 2.02927800631716, 3.018227270797292, 0, 6000, 7, 6, 20, 0]
  - [61, 10, 1.5007823671381086, 2.697923961450162, 0, 6100, 8, 6, 20, 0]
  - [62, 10, 1.6729374387717582, 2.8516133082168227, 0, 6200, 8, 6, 20, 0]
  - [63, 10, 1.891987015049066, 2.8792053826990673, 0, 6300, 6, 6, 20, 0]
  - [64, 10, 1.9760287958875322, 3.1353956251907507, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 1.6261362579018692, 2.779225830578508, 0, 6500, 6, 6, 20, 0]
  - [66, 10, 1.4634389463407549, 2.5972172169337147, 0, 6600, 5, 6, 20.01, 0.01]
  - [67, 10, 1.609610284687607, 2.670444099436648, 0, 6700, 5, 6, 20, 0]
  - [68, 10, 1.0429332056094724, 2.1274179072387502, 0, 6800, 7, 6, 20, 0]
  - [69, 10, 1.566096294881923, 3.0719269822516826, 0, 6927, 8, 6, 20, 0]
  - [70, 10, 1.3527709065861953, 2.470952968375147, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.3228872133619498, 2.4951665183849188, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 2.1110479351470475, 3.0603325198680023, 0, 7200, 7, 6, 20, 0]
  - [73, 10, 1.4524186529213745, 2.569310965356625, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 1.1673398811739124, 2.4885690602776367, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.7137982305396022, 2.5200439580319847, 0, 7500, 7, 6, 20, 0]
  - [76, 10, 1.4351882335561124, 2.7438034396627367, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 0.9930894208321784, 2.1553776108669793, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.322810169687691, 2.3843894660214575, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 1.3437935454532859, 2.6301694414344285, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 2.068446362436595, 2.913220899303248, 0, 8000, 10, 6, 20, 0]
  - [81, 10, 1.5704355064162052, 2.5624479488656915, 0, 8100, 8, 6, 20, 0]
  - [82, 10, 1.5923092011811426, 2.9050817508499382, 0, 8200, 10, 6, 20, 0]
  - [83, 10, 1.7313068182632698, 2.757806891299682, 0, 8300, 9, 6, 20, 0]
  - [84, 10, 1.908240497382096, 3.0471527743259244, 0, 8413, 9, 6, 20, 0]
  - [85, 10, 1.7112295234288295, 3.0427738665528055, 0, 8511, 8, 6, 20, 0]
  - [86, 10, 2.1528982689115934, 3.450626915324133, 0, 8600, 8, 6, 20, 0]
  - [87, 10, 1.4179073983927553, 2.8365508953411447, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 1.4414067467726932, 2.8184778914244855, 0, 8800, 9, 6, 20, 0]
  - [89, 10, 1.674425910615901, 2.920239524218423, 0, 8900, 9, 6, 20, 0]
  - [90, 10, 1.9984722709694942, 3.11415468828845, 0, 9000, 8, 6, 20, 0]
  - [91, 10, 1.951668931231475, 3.2282671685043236, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 1.6686005571555995, 2.768924201916919, 0, 9200, 7, 6, 20, 0]
  - [93, 10, 1.4533692158640443, 2.7750091257907403, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.7602904595841289, 2.955995144328212, 0, 9400, 7, 6, 20, 0]
  - [95, 10, 2.1609101239130424, 3.021663489274472, 0, 9500, 7, 6, 20, 0]
  - [96, 10, 1.9607599250519325, 2.7897558451541538, 0, 9600, 6, 6, 20, 0]
  - [97, 10, 1.3573755649081642, 2.650122402096982, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 1.4008505175381338, 2.6053883381100325, 0, 9800, 9, 6, 20, 0]
  - [99, 10, 1.5554390359998191, 2.6547799428298307, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 8a1795b3e10573ee
