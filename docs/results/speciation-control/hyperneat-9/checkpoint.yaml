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

rng: 5393103721043581060 13604609876489594144 16541621009972347534 8594260007981954634 10336056396821523481 1685033303346836077 11115462492070835017 7110872682194771849 16506355110488565293 17461755849164848764 13490114177461628931 3636749979036054281 11196981529532779891 2333677512844606930 14552039830905169706 12585472284519184021 9481645899097719982 14877550377906230379 7208958350978218073 9329871648567105329 16158809635608063294 15053185993405310779 6715519662661695203 6368813170269848413 12344841228831900619 14090661514057301339 13931715038752670465 7099887810536370973 14997646494992180134 4354500790096453382 1698226230761237517 15172544081037298910 3667807832378608963 18105598780968614869 17468423289141420409 4143402246553821690 16822971639168414537 7953458907292788767 11622111315952336065 8477058711742754213 8416681316756335687 15591152324597822236 8698812996592781722 16745192432013506439 1459764973774770200 16985710584441712452 639133808537849831 6305689300408034006 4597275514332878542 1665597197097179409 14820947870041957806 13151726335381541508 12273880092225798151 14548718420651513211 5660956677617838742 13313413292338857624 146690259879644084 4312765304348296080 16687462522198638958 11742497035051826616 10062793758282243595 3598060931047304331 13304125775586984858 17738534185015867809 124396745041037747 16412415700858717425 3265896005142282014 7075548912773830205 17200348734267158053 3401454901932424957 13569935171656107531 15521370723690468569 17612654498432910426 12467639134350023221 5132580495809003116 7249638444540806943 672096122637603092 2998514494238651883 3661662071070098265 2421660635569171136 5253061436369058076 3281655567944831164 13458708915916080735 9498381037993034104 5862928669725988299 4964722322238859185 82774900586809132 12450731931601096346 13993402156998761872 8308694300738976595 2197864158573929665 14269866932675736629 11262298063511400418 7813777086514942056 3710743830388356645 18156795056955811110 10403590785508776654 7371090647137682557 5747763948790492596 2029998939798934432 15825205382162595577 17483938890098918400 13634238107012709503 13173358402119564326 2898042486288086592 8102895563750707487 7658622658063269519 16131109943306878161 829301304666299242 2824962750457315127 15009859618725170889 274253307550407924 8765478397768631101 12826504795681827777 8781167686041194121 14179201673424445145 2931499836927518809 3369264639657345945 12313313210451574601 6960563833887103903 623291873997470348 13525972691170813493 6318173118161111990 10062899714562520297 3918453992626893135 1309296023577382549 1844817632762172424 10315535880169658512 10130799148749142225 11677427650768276875 4256681151482322208 17174851381738207399 8652729149040399153 3300428216442280448 1044057661036552876 18184813763474158752 9781399473705791438 16821325638233251828 17885647117600321377 11795638628317994211 4981128370671597545 15662344871699956923 2787278199906521575 18185293847460088104 12853368745168856910 3830240912417700606 13875047073472778536 15810869846010141228 7420644158763233027 12368478374220348343 15882540996767156204 8040315917667290739 14386611856907314937 9722577400794124824 6373117173880332050 17053891615874210336 4428721357188680826 11905953259680524138 443178199058985363 18404849726522835245 11274606227693721223 11951426966966761622 1587219261432250001 14192033740087072879 1932464790724108176 11015289233044419341 11659882087364583209 5993847130500948867 6712989349753734361 5600412840451433106 1998190307239116995 16499337279900634644 133394794701259057 12853146677992811134 16072631540274748512 4592962814182809524 1429188999225135420 12174643764673033514 14367760025236718005 2223317726866389686 5399007726197582763 17927289111892480900 11291436535757091080 17094849199149173246 3781098010117070897 8205587406812925881 3890047858048133042 5553468705040814886 15086678710731771582 7759655352100483047 2234001359353093927 9539784241588353538 13570178126781285046 6395883190494472890 9580677450669035226 17705332352465228415 16786911568745715521 12495026566037117093 16574254225345164874 4721360902065388687 6212410950866372068 5347671811076863306 7098480506107391906 15227328496614435888 16323689863277793572 12641747503385048389 16845469710048227369 15232708449664928121 8893243053029229141 2608887318700256618 13005391729457795812 17889707831052361954 6230776818634478164 17742237553820018779 284177309583379250 14754948223795447954 14077399563982953000 10735335494612459366 9840681015003727707 10325480540421632379 17990983480069125520 16193467706758540528 1270392536035288636 8956038907824354155 16414173289884237744 11436708406369330027 10966896973603082739 13884600810713838842 7559268902773599011 7708453124270454574 17507876720000763900 12864743128007681853 2675015014933244327 12782862294310550697 16213582447916193197 18085671511693059120 8464002245932747739 9990591644488393221 9491275232352928946 16904511620673857347 5716910926973580434 805744805906570550 9650923671209882673 6638860770818195693 13495897673945483488 5081054654766315500 15054946199555709869 17257861639987906927 3613904224159945963 6123460872283849284 16381948519208304318 697385413647943391 10214815178666818681 12656902232594434420 18099506362212123895 15666910321392484615 2857957408631197923 16922719684093662064 11506423849520064467 10495350545817839952 3806006784980307949 8907790093218536983 10322166128351597519 12834442403159500214 5714604368227002687 14773556516664718407 4786927035697400849 10794993673726637442 1404447294159901572 14805922462669342425 15177140740642287854 585737227150016843 8620247093343972986 5196615120445753740 17683170366190292828 14361512325270252776 2137977999417633549 6184001059537136139 17298089962046709215 15388319585531832857 5239009137943589326 2865153985519663025 12526319917319926370 17130186288424359817 13961011921319485474 7049250614194891650 8060918412758836600 17017527641714018698 9661407893877602285 18413070378613024615 9325450778015375642 12633950845123031851 11946244914854531361 5172369298330749284 18089925510054995903 15805044105377341131 15211851623714823970 5386234529211559851 5343651730878543450 11415433568381306415 8664916108281662810 3320937832150066460 15051982932005578892 6891449582802253731 17859236049411915949 17113224821372748111 7383666908061840003 12314057449209071134 6450596136588856989 1401103878494047295 772526857740592825 13616110989222098530 246
next_genome_id: 10100
next_species_id: 94
threshold: 5.1000000000000005
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 6, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 6, 19], [12, 5, 21], [13, 5, 23]]
  splits: [[0, 5, 9], [0, 6, 8], [1, 5, 12], [2, 6, 11], [3, 5, 13], [3, 6, 7], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3093962415681462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282938911450786, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.068847614572284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6366934194539904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8308813176021528, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0209321386228953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.03923887067664364, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3315563399601045, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0209321386228953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5025613719140601, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3578039539071036, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6698538179562379, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2520632577502824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0675896744805886, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282938911450786, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.377259392660551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.469401563190673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.450491652054155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9488968700304588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.86200817859333, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.068685276137147, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7013899656724243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47436276327740357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8201059671450281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.29780639031001366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3315563399601045, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2370223791496175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37552759315471557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282938911450786, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3798840767066256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47436276327740357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3576289551011527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5768769571800824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7893549710804797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3315563399601045, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0209321386228953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9360036200713762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9470226080336013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7396140400180315, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9401886103589128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9775594819011135, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7396140400180315, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3093962415681462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47436276327740357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3475497456289436, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33155066886402335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7893549710804797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6685811489097193, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3798840767066256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7826191646860232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7757550575541217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5768769571800824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7893549710804797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3315563399601045, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3093962415681462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990451693932417, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.417365524445131, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3093962415681462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9549756171480726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0230759053938938, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3798840767066256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47436276327740357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5016355577334262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5768769571800824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.625954526651199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2232344572999154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3315563399601045, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3901011963755758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8891264912824439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.068685276137147, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0209321386228953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13238403159119216, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6701714072678869, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.068685276137147, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3798840767066256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7329843262601243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.063723760652552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4461730848284762, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7396140400180315, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.035720598151070815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23807012106252623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1969157758932061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28601219400643707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2664871412265717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2557540961567693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4124593071665166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06379550665468532, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39217396031519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5200383132028021, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23807012106252623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4402201916357208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.719875764314643, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061248355422129475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4030516509330777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1775586530544322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.07171989581368243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39247340840312117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3241211048644761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2335157574084614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9175242764316117, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4186574301174466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16741773978850122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39247340840312117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2335157574084614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07088345891299896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39217396031519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1087850962219732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.523166529622809, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2335157574084614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1265212550462245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.035720598151070815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23807012106252623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3715813597698379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0555344613806619, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07088345891299896, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39217396031519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4291535709276961, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03620774009031677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.582856533268422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9326766525633895, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2323944798168487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5062879234594662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3972314935262953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4995874360696736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2664871412265717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4102748353257786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7892055109686861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9918127619013823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3849361562767185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3989238336208718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8375292005437416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6641218667403703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10941094243540617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8228018243687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061248355422129475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3428502009536234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1775586530544322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3989238336208718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8375292005437416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.237011798249509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5127250809117524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800925587674458, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.061248355422129475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8811980207816963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1775586530544322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6837720840507953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39247340840312117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2258377850202895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9742124664083216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09841070278385969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2335157574084614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800925587674458, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7057108102828527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39217396031519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6062927230885686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39247340840312117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5800925587674458, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.035720598151070815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23807012106252623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4353507937253438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.146142571163709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3569578181028699, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05170270045614396, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39217396031519364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.035720598151070815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23807012106252623, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4553390506918913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9012439242460214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2354021047935249, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9694501090363143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1969157758932061, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28601219400643707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2664871412265717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2557540961567693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17342558872662306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3120633324149558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2600575176985118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6581965639726463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9821851723913244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29623683767217956, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2808706671901926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10941094243540617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.182654786097609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6650668564422786, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6293048941766284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7057108102828527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8674193218250115, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3989238336208718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.37879581560811326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6737005030956826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2335157574084614, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1907337769035406, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9458216950337742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.846416697965801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46842667422008644, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.035720598151070815, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.37778411312861804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5152175735062068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4784950668110235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2763629644322164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5494502223153361, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05855972606728667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1328948375546557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9094738533558993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8380156773284937, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04500194683337816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47954254040301064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5992984336306304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.315343340699908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024370503023096665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10627655662652585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5810276431708007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.00796494524967839, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.90385269707649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5735646544548997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -7.428185038860549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39799941063718014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45729856862941826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4532095499342368, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10627655662652585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1941574228663527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1548374382438464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5260773142816153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44017659738434867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -7.954082699307406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5569299764537439, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10627655662652585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.408362014742059, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8018306309660256, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3355547649369537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19275804752561543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5544857112619666, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7423707389302998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9382264418598323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9486947758463189, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.10991894291141746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17669212977169652, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2740584217452835, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9827720297809897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39799941063718014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48946288765212853, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10627655662652585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5092611748223814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1337222772203441, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09613555740053217, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5831656093944264, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.559780435702443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10627655662652585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03054097523803692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3780977695941072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09390718168816384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -8, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05855972606728667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.515421318720209, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29153524614638426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.784457236647336, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029048994136797207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7377457762238486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5790026057513776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0441445025025349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4863847939829017, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3352526313864035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.327726574035897, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7858702728739309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9327603613819733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17814054212828423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10676461145102675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0641093561553177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.086844609821092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.609846634093732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6328184398462648, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.66500595721716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6990509512252486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3352526313864035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7858702728739309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0634185817781536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.730102976487575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.169191481820551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0641093561553177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5775204578982334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.086844609821092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2593830441405798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.812342843640949, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6409030245121161, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22417903194191102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2866509924037761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3779871157170396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.596667550508383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6759472630501953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4900443260553083, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6550844737775406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04065619600205628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6635595953604001, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1244967756392448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.625821249011318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.086844609821092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.609846634093732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30824547921048207, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11336019756993043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3352526313864035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4376588991153623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9894062744434715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6990509512252486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7377457762238486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9748284012243458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08462794199888413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6550844737775406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6841772231732979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.899743247625145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17814054212828423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1244967756392448, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3195840004424415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37164522158273944, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6990509512252486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27423788851280917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0723031099504412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.09755046490688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5790026057513776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07966417889922789, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4450787342901316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4830033135991652, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.609846634093732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5457451705859978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11336019756993043, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17814054212828423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14518562307857608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5351242242010642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11501711234545603, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6550844737775406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4569647767494818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1974470822766246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2866509924037761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1387524838713248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8720879965461423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6759472630501953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3152656791150374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.22089534618040396, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10392868842253986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4443208112008086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029048994136797207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7377457762238486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08971301014938454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7527621236198363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13892067984383588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5790026057513776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.605709759806479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5057068372839086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5643131388285354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3492645075749959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3088215048094987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9556904852540107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7223324214688926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17814054212828423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09737817697603884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4908448012604762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6432451243185242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5667552014513793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8741213660002985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2777253803820914, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34164188483515834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27267670608751243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1387524838713248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8201431386054541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6759472630501953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5359447762882559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.72274410029725, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6550844737775406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029048994136797207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09023035709590205, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18313652294770302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6966352566784777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38157482185646574, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.224675202772916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7025620040076798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6923798638496796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5327137076965026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1572889831807944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.838681931782435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.4714438118350537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.943868338559026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30824547921048207, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46401800788335634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.730102976487575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.169191481820551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0641093561553177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5775204578982334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10576340654660199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8775130106148972, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3546306124642992, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3759816365634044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9189821297954622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2866509924037761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1387524838713248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8720879965461423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6759472630501953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3088215048094987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44127873124399075, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2598561481587469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4773491758900893, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063999385055575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6755658038990323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.514987823448437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575384185937624, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4014772048448261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6573545683457196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2788484260886815, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4699571390666686, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.174330567158707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.908289772133885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.230071734503917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8489472425365525, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2472404428845577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30357454474717327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7812921139892486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.924745486352735, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39047209096845154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5327829651615184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.25659720164348243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5927266787219772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575384185937624, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.174330567158707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3474419525285344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.908289772133885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06917724991285024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10165631384718443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.632962119439431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575384185937624, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41869677166354224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4521514415265809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.15466063545412245, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8846862153685486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8438325058437154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.046583461924531167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8482990306958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.611485013184764, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08345116278191056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2322347237174299, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06917724991285024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.046583461924531167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.809858440720447, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16666195024362618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3551339966974114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47086511289841493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.9824701361462176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6162764184772342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27020230817620594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.608471385906575, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7090142436444968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5321174313794756, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1416958102297774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063999385055575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8006063434739603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8306331613468638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.809858440720447, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7552102421400757, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9018910078289726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3253323858766667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6671000152224402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8783195645842715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.494150103414375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8306331613468638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18969317975501077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6699686589005553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7677612816271778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.604620861606151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.690585476846359, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8517423493561395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063999385055575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35769470167846734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8306331613468638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.809858440720447, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37844276727129755, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.007757040465286, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.908289772133885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06917724991285024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 5.632962119439431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8306331613468638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575384185937624, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11242303312340646, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.773930721495504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.058969121111814626, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2686062275849692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063999385055575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0034457145430325242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7920836965049858, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5220529730069285, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.033411503762805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.908289772133885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6063999385055575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.046583461924531167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7575384185937624, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6319988872700661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255269939604544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19882106347222642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.150707616583304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5412754856253477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06620411980328988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7600134862275796, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3906088402664087, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255269939604544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.150707616583304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5412754856253477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06620411980328988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282938911450786, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7361448177561797, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0612767315619838, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255269939604544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.150707616583304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5412754856253477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06620411980328988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6542644691381452, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.31565976269193896, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.255269939604544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.150707616583304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9180559644272945, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06620411980328988, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8282938911450786, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10050, 10053, 10054, 10065, 10067, 10071, 10075, 10076, 10077, 10078, 10080, 10081, 10082, 10084, 10085, 10086, 10088, 10090, 10091, 10092, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9913
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0209321386228953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0502913960837796, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08011174176067629, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.043737787720852, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7675899575107584, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.12995442686101022, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5311857294780167, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.895792540503135, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7396140400180315, enabled: true}
  - id: 80
    best_fitness: 10
    last_improved: 93
    created: 85
    members: [10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10039, 10073]
    representative:
      id: 9943
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3849361562767185, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3428502009536234, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6581965639726463, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3989238336208718, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.39247340840312117, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.3106049225040044, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9126327867754949, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4867903211355412, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.247151769324499, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1096956101151738, enabled: true}
  - id: 85
    best_fitness: 10
    last_improved: 92
    created: 92
    members: [10038, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10051, 10052]
    representative:
      id: 9957
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9006260375992434, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5823732325968444, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20805340349337212, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -6.818926609901103, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16563940371097197, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4831833716259888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.05890924681674409, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.43894337279625384, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.648254659048597, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3571828033119349, enabled: true}
  - id: 89
    best_fitness: 10
    last_improved: 97
    created: 96
    members: [10055, 10057, 10059, 10062, 10066, 10069, 10072, 10074]
    representative:
      id: 9985
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6550844737775406, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.730102976487575, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27654259829504974, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.3737632425205124, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.486885562244207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.351209976054194, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5929739810605859, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6270039759172622, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.049973559676512125, enabled: true}
  - id: 91
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10056, 10058, 10060, 10061, 10063, 10064, 10079, 10083, 10087, 10089, 10093]
    representative:
      id: 9987
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.020583392331357364, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.180054153034776, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.0714198702036952, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1400762695557156, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5571668848014619, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.24359174520728843, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.028012010488245642, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 6.350739929043486, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.38458382591029566, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.12122240736926, enabled: true}
  - id: 93
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10068, 10070]
    representative:
      id: 10068
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.605709759806479, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.864741694111248, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.220522079904739, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5057068372839086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5643131388285354, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.084545756490221, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3492645075749959, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.017545413023708, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3088215048094987, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1982895022506903, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 349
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
      - {innovation: 0, source: 0, target: 5, weight: -0.030762161145085676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45096011410309395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.655133025123126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19889190960365943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44318309441139453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04504419831711762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.690174165551168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17878818350142045, enabled: true}
history:
  - [0, 4.03820325508561, 0.06641180857233181, 0.4459285032639543, 0, 79, 1, 5.7, 10, 0]
  - [1, 6.980281987620666, 0.26244974005082694, 0.9745779111387508, 0, 146, 1, 5.4, 10, 0]
  - [2, 9.997941673956857, 0.7858012755487945, 1.8000610267660444, 0, 204, 1, 5.1000000000000005, 10.01, 0.01]
  - [3, 10, 1.3824224796136675, 2.141578510847808, 0, 349, 1, 4.800000000000001, 10, 0]
  - [4, 10, 1.518142788313505, 2.5506738620469402, 0, 400, 2, 4.500000000000001, 10, 0]
  - [5, 10, 1.6367829684365258, 2.272560322284448, 0, 500, 2, 4.200000000000001, 10, 0]
  - [6, 10, 2.1250278945260206, 2.8914307466262477, 0, 600, 4, 3.9000000000000012, 10, 0]
  - [7, 10, 2.6547552768196403, 2.773959032910767, 0, 700, 4, 3.6000000000000014, 10, 0]
  - [8, 10, 2.3832427094068764, 2.586097379203143, 0, 800, 6, 3.9000000000000012, 10, 0]
  - [9, 10, 2.0876729253370625, 2.6217574406730524, 0, 900, 5, 3.9000000000000012, 10, 0]
  - [10, 10, 2.5535061729333175, 2.8732624219254266, 0, 1000, 5, 3.9000000000000012, 10, 0]
  - [11, 10, 2.3902913413134597, 2.535192786340009, 0, 1100, 7, 4.200000000000001, 10, 0]
  - [12, 10, 2.909132765398494, 2.952827091802438, 0, 1200, 5, 4.200000000000001, 10, 0]
  - [13, 10, 2.7420881968248225, 2.8319564842739813, 0, 1300, 4, 3.9000000000000012, 10, 0]
  - [14, 10, 2.2849806661256937, 2.5173576695217568, 0, 1400, 6, 4.200000000000001, 10.01, 0.01]
  - [15, 10, 3.1749759035270433, 3.3012387768098064, 0, 1500, 6, 4.500000000000001, 10, 0]
  - [16, 10, 3.052052496935612, 3.1530663473799834, 0, 1600, 4, 4.200000000000001, 10, 0]
  - [17, 10, 2.46033574607569, 2.7878462242677853, 0, 1700, 4, 3.9000000000000012, 10, 0]
  - [18, 10, 2.782530480825959, 3.1569923278935876, 0, 1800, 7, 4.200000000000001, 10, 0]
  - [19, 10, 2.710640708630671, 2.9453020445814766, 0, 1900, 5, 4.200000000000001, 10.01, 0.01]
  - [20, 10, 2.7522512619614594, 2.8740832726469954, 0, 2000, 4, 3.9000000000000012, 10, 0]
  - [21, 10, 3.270231904228633, 3.1922871227809595, 0, 2100, 5, 3.9000000000000012, 10, 0]
  - [22, 10, 2.8199515747993886, 3.327119152917914, 0, 2200, 5, 3.9000000000000012, 10, 0]
  - [23, 10, 2.7405920201554053, 2.9097469899181365, 0, 2300, 5, 3.9000000000000012, 10.01, 0.01]
  - [24, 10, 2.597100764366998, 2.827491658970152, 0, 2400, 6, 4.200000000000001, 10, 0]
  - [25, 10, 2.8028953974084216, 2.791709241585683, 0, 2500, 7, 4.500000000000001, 10, 0]
  - [26, 10, 2.7215469171584585, 3.1961777430425276, 0, 2600, 7, 4.800000000000001, 10, 0]
  - [27, 10, 2.712241392253012, 3.059951651970695, 0, 2700, 4, 4.500000000000001, 10, 0]
  - [28, 10, 2.16488796892672, 2.623074872996879, 0, 2800, 6, 4.800000000000001, 10, 0]
  - [29, 10, 2.40562915299782, 2.7836252876419922, 0, 2900, 7, 5.1000000000000005, 10, 0]
  - [30, 10, 2.3785267562611376, 2.916861482870326, 0, 3000, 5, 5.1000000000000005, 10, 0]
  - [31, 10, 2.1308715924295045, 2.8590089689902536, 0, 3100, 4, 4.800000000000001, 10, 0]
  - [32, 10, 2.615527518402059, 3.0440508435181117, 0, 3200, 4, 4.500000000000001, 10, 0]
  - [33, 10, 2.623950310433176, 3.1947813945653656, 0, 3300, 6, 4.800000000000001, 10.01, 0.01]
  - [34, 10, 2.4882685939757097, 2.8868560890122, 0, 3400, 4, 4.500000000000001, 10, 0]
  - [35, 10, 2.4482372548706577, 2.9646084955057486, 0, 3500, 6, 4.800000000000001, 10, 0]
  - [36, 10, 2.61169863464444, 3.066907356654804, 0, 3600, 5, 4.800000000000001, 10, 0]
  - [37, 10, 2.4363739468545695, 3.2324664979135065, 0, 3700, 5, 4.800000000000001, 10, 0]
  - [38, 10, 2.191781452436801, 2.825102045861199, 0, 3800, 6, 5.1000000000000005, 10, 0]
  - [39, 10, 2.6748082206305113, 3.0113288565539382, 0, 3900, 6, 5.4, 10, 0]
  - [40, 10, 3.0542457504455958, 2.919814133544184, 0, 4000, 6, 5.7, 10, 0]
  - [41, 10, 2.6599816854624616, 2.9325312544927633, 0, 4100, 5, 5.7, 10, 0]
  - [42, 10, 3.07196957898684, 3.236405745123044, 0, 4200, 5, 5.7, 10, 0]
  - [43, 10, 2.693699442525294, 3.1553831878978844, 0, 4300, 5, 5.7, 10, 0]
  - [44, 10, 2.7764384562265794, 3.007447104634022, 0, 4400, 5, 5.7, 10, 0]
  - [45, 10, 2.4945139510184737, 3.005207529805532, 0, 4500, 4, 5.4, 10, 0]
  - [46, 10, 2.850430644568984, 2.9067591436678137, 0, 4600, 4, 5.1000000000000005, 10, 0]
  - [47, 10, 2.606023733702945, 2.904237917263037, 0, 4700, 4, 4.800000000000001, 10, 0]
  - [48, 10, 2.657189109246441, 3.193469743908294, 0, 4800, 6, 5.1000000000000005, 10, 0]
  - [49, 10, 2.396981743020771, 2.9432436656126204, 0, 4900, 5, 5.1000000000000005, 10, 0]
  - [50, 10, 1.9926540708055172, 2.379290450823541, 0, 5000, 4, 4.800000000000001, 10, 0]
  - [51, 10, 2.4190094903708212, 2.4366871373850607, 0, 5100, 5, 4.800000000000001, 10, 0]
  - [52, 10, 2.6901057664118624, 2.8768759093567464, 0, 5200, 6, 5.1000000000000005, 10, 0]
  - [53, 10, 2.5403961649408418, 2.8981482350808707, 0, 5300, 4, 4.800000000000001, 10, 0]
  - [54, 10, 2.6577842955562367, 2.791354886152975, 0, 5400, 4, 4.500000000000001, 10, 0]
  - [55, 10, 1.9500729330107196, 1.9040426244371687, 0, 5500, 5, 4.500000000000001, 10, 0]
  - [56, 10, 1.8871815149321012, 2.268435355711348, 0, 5668, 3, 4.200000000000001, 10, 0]
  - [57, 10, 2.5880259880395697, 2.5038222991555874, 0, 5700, 4, 3.9000000000000012, 10, 0]
  - [58, 10, 2.4632617644993853, 2.804219961146361, 0, 5800, 5, 3.9000000000000012, 10, 0]
  - [59, 10, 2.2060498864661495, 2.791929692311676, 0, 5900, 6, 4.200000000000001, 10, 0]
  - [60, 10, 2.3630320981559674, 2.8580562419800497, 0, 6000, 5, 4.200000000000001, 10, 0]
  - [61, 10, 3.3041921670808807, 3.4028046135760297, 0, 6100, 5, 4.200000000000001, 10, 0]
  - [62, 10, 2.9352391403412317, 3.249117027715949, 0, 6200, 4, 3.9000000000000012, 10, 0]
  - [63, 10, 2.568889688164347, 2.863876174586109, 0, 6300, 4, 3.6000000000000014, 10, 0]
  - [64, 10, 2.7760894738442676, 3.0535747832123303, 0, 6400, 5, 3.6000000000000014, 10, 0]
  - [65, 10, 2.78560582420755, 2.9966684844835, 0, 6500, 3, 3.3000000000000016, 10, 0]
  - [66, 10, 2.6814192140675654, 2.8812463138293585, 0, 6600, 4, 3.0000000000000018, 10, 0]
  - [67, 10, 3.6359603885310956, 3.3012986696252726, 0, 6700, 7, 3.3000000000000016, 10, 0]
  - [68, 10, 2.1506080527511635, 2.9033889240819906, 0, 6800, 7, 3.6000000000000014, 10, 0]
  - [69, 10, 2.845679115244703, 3.1285106205203745, 0, 6900, 6, 3.9000000000000012, 10, 0]
  - [70, 10, 3.4022850807916867, 3.689604033390211, 0, 7000, 7, 4.200000000000001, 10, 0]
  - [71, 10, 3.418725427515055, 3.5508324878161335, 0, 7100, 5, 4.200000000000001, 10.01, 0.01]
  - [72, 10, 3.498939705574141, 3.505476848102399, 0, 7200, 7, 4.500000000000001, 10, 0]
  - [73, 10, 3.0977440771966718, 3.2126976161321137, 0, 7300, 5, 4.500000000000001, 10, 0]
  - [74, 10, 2.8457318441706345, 3.2091417004593157, 0, 7400, 5, 4.500000000000001, 10.01, 0.01]
  - [75, 10, 2.499353809795125, 2.9569940343024506, 0, 7500, 6, 4.800000000000001, 10.01, 0.01]
  - [76, 10, 2.4871497078272715, 3.174927589460097, 0, 7600, 5, 4.800000000000001, 10, 0]
  - [77, 10, 2.8243825939980263, 3.252478979793566, 0, 7700, 6, 5.1000000000000005, 10, 0]
  - [78, 10, 2.569675902506908, 2.924156693596888, 0, 7800, 5, 5.1000000000000005, 10, 0]
  - [79, 10, 4.073200880289941, 3.721490956540213, 0, 7900, 6, 5.4, 10, 0]
  - [80, 10, 3.7095139707985125, 3.6370447259086007, 0, 8000, 5, 5.4, 10, 0]
  - [81, 10, 3.072045641108673, 3.209139852510713, 0, 8100, 5, 5.4, 10, 0]
  - [82, 10, 3.1177857645857308, 3.2870116443400224, 0, 8200, 5, 5.4, 10, 0]
  - [83, 10, 3.4900318680362927, 3.4258806323182194, 0, 8300, 5, 5.4, 10, 0]
  - [84, 10, 3.489794551753485, 3.3964227949494235, 0, 8400, 4, 5.1000000000000005, 10, 0]
  - [85, 10, 3.9307909785196875, 3.5803920174262394, 0, 8500, 4, 4.800000000000001, 10, 0]
  - [86, 10, 3.4580576387808653, 3.646551505430783, 0, 8600, 5, 4.800000000000001, 10, 0]
  - [87, 10, 3.6180976614314444, 3.6366754677494364, 0, 8700, 6, 5.1000000000000005, 10, 0]
  - [88, 10, 3.1523636427801893, 3.5046773206051474, 0, 8800, 6, 5.4, 10, 0]
  - [89, 10, 3.3833784613878373, 3.5405111064935744, 0, 8900, 5, 5.4, 10, 0]
  - [90, 10, 3.4643788444925474, 3.409984337261511, 0, 9000, 4, 5.1000000000000005, 10, 0]
  - [91, 10, 3.1962518747544486, 3.4841034921105742, 0, 9100, 4, 4.800000000000001, 10, 0]
  - [92, 10, 3.7318186271303113, 3.800311478057407, 0, 9200, 4, 4.500000000000001, 10, 0]
  - [93, 10, 3.149335034715095, 3.4563436618415397, 0, 9300, 6, 4.800000000000001, 10, 0]
  - [94, 10, 3.468094610254352, 3.644957066071011, 0, 9400, 6, 5.1000000000000005, 10, 0]
  - [95, 10, 3.577221354577036, 3.500389851061703, 0, 9500, 4, 4.800000000000001, 10, 0]
  - [96, 10, 3.550857971271961, 3.6613810269350213, 0, 9600, 4, 4.500000000000001, 10, 0]
  - [97, 10, 3.226841955812637, 3.424149971761608, 0, 9700, 5, 4.500000000000001, 10, 0]
  - [98, 10, 3.313527657304961, 3.6480333628846933, 0, 9800, 5, 4.500000000000001, 10, 0]
  - [99, 10, 3.5204187823266073, 3.6697901873966616, 0, 9900, 6, 4.800000000000001, 10, 0]
# checksum 5718f3545e0a1c41
