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

rng: 6188505121633674454 14095800676571811099 11460732012832509279 15644319786317691555 7668027770815007631 4856987359598992525 13606113374317041041 18284945307628779577 11187610738871629773 6358431840559105954 18369817869879429828 17973270389125378985 3176938890543840173 1219578174911202422 6000115908031814840 3756267399226212186 2082071110661806192 17149345251219337755 8514103699303905996 2695756780455897879 12188018144058856206 3651724320825230558 8427231180531094605 10417050924165107223 4234967694802611308 6483864942304945858 18264628581797840915 2493608151520188526 13353766776262763205 8891408645859627747 16003092610107870514 11637673555364887354 11683209228159228196 15540502475237191415 7429356645397789154 15544525993124108971 10622629616651682663 8883694622437611666 17620911786130843358 10126779446455698043 9289428648228938371 15865741584712511402 14616945185355704419 3083664535225692777 3237399862730734756 17312563087452573363 14927756080256282344 10987552579435345965 655081335849359843 5438419291703578270 8377757889088417364 8717480443200902153 5774147565918403559 4291216746881279179 2317434775941311485 9022544386145281546 7294456667417976040 16964681785704096421 9309939724279826378 1806768745429156095 13496890019337349125 7535119229384611490 7243562462184715585 1366278326852910624 6999682329687522359 4024643766971260882 15328875969606899534 11561426078139190155 3264300539739240398 5022917317419836755 331197070366836855 1799099753386800841 9657298200566576640 17243335514315544196 12121502438415889032 5060835069919331614 5734293107522387609 17950140013532208715 8178979282791146875 18109391688966054479 17179818637745499696 16423145312176527577 18084786408827895151 12298982024191599965 17166715030726047251 14870206694776284962 214709977944601726 5563743040128145165 9112678857712603803 9649530578917482998 12918461723219152554 8711644980431858395 36749185754081588 4512315186213678121 15254712014679882834 12851842075811616787 8474743116827615770 12760533670734797250 17367109265489772611 2780808542672140315 18322895027188335385 436334050028062462 16680469326518454434 8738227018836070574 15938310926036057890 6181844062959890675 2940709462705853640 12090419825894701940 3696280711059415554 17034769061990129022 17653530144744704954 10510335038793393708 15532094973728552311 12654444006278174407 7746853448619686377 17538381984523002201 4748678185167863536 11236426622367157572 18406657012219158453 16051201449160705916 6067157301913943327 1257601899230977419 10856539007953256245 421269019699188102 1445170216194055257 5257385246414365620 2458320670945827566 16142310771024733147 5076354614414651286 2857895409622087563 4131677489519198314 9271428017424134929 8415969510833942518 4588584569334316522 2082715966856732618 17135296798118337658 5696050105111227082 922040514618483402 17826454292511160086 10479908975967114994 6823136174461120840 14305493616177657760 735860545128204907 14534447295410896285 10679130682276826378 1057800027169215989 15188082286347144097 1097144406191413692 1626973029329473810 5406644027425474496 2200403596604448883 551915899595958616 17113773892147404761 5672397794122245432 13878643684459552959 4122193500816367410 10706697038401801167 8174732332624950001 4485167537606972030 13267126215937133059 14673518648052944355 6225687561881533362 11336369648045899443 5943986270404534955 16263571322062737837 4875694986177999314 5953215325747393058 18123366884613414361 11894504658155266996 4043475499040819606 14868386686785425926 9817439084539651314 15121003541025532595 17002532039360067113 4795354039155987419 7408468004649930697 18329307049209456775 14892194480418875867 8582942871654167310 8607768213346118404 12913384738311390858 15358950241139465431 17601642626618184898 11675535079692840361 14372221364317794099 9634144940762515214 10549565364371491285 5816740016002273215 14704645584934164494 8020229239152987113 1432866169843623455 4702193975377205046 2481434727234648753 18050244979802237570 1363626665272936492 8504332935409110389 16312074643292911469 6571421178915128751 13894596177703059361 492299359352843594 12078124200626759471 12566198803700470892 4479255030416385183 18420751810447752181 2442352227047924862 13820761787559092506 11801723305353495298 13022254511479188158 11465207318285742484 5262645970530548184 16559616070883250329 16066872072954158619 6400553671829455796 7171882910379329195 11772138067679049803 1035547509241058708 274117264267105059 7367016435343802566 17001137286448496637 6376261729568788566 6906827330502809911 14753949083590581639 6684377390801492871 6078602391819190655 12464909749605153950 12083571867068827401 236326212001050063 1953234702700296191 14894728425263468896 5558225093606579779 13334618845118163888 8253950089428202278 5590828727683439879 4797310460750621876 16388267409289846315 11752767719544793347 6633166614249971181 16701877181004981195 11455633549000128389 16721489957903121989 15371807494050316267 10321338594043291530 10036551167324699026 6435912060214488160 17769320707009705650 16513220232325631654 11723367496413811325 548759814093173730 8044522562362477645 11506258815909953355 3544079521966903486 14846582598903955545 12852455492348163607 14993737062747249759 4108109079924168703 6003173819157711287 9283081384783343661 7613347638097488276 6680927492571833207 10485715408613672308 8674492739918315561 1320102695133757487 7905617308928350819 8470636505200177629 3163180332843378974 12692859000549283904 14686661687855506740 8862487294695884883 201598817279300681 6407504005170789435 12447185524126451870 10656410264553466290 2806503352636830459 11876496214717740811 15522320160375313064 13227059955374079970 8516542301195697718 1871956348290003643 11551861306126960626 13472023579025884463 17174011002830397593 14890543471799469423 14336039759058677096 9315790239642203140 5079402133189819804 12004583304152410140 17608230549148960235 12614568166760877799 1950600341583258061 5334665145323033463 9501615445651562989 13329019745474494185 5052850378141139773 9015006109146654557 1847523027436685582 5476090083769720812 4704136502255245699 2396515938208119047 9643461777541852922 10639385524548098815 1011448603694299120 17215093479426423415 6425319090190414084 10408333610114409866 4711066327762229045 18251294146128363870 10854958855307551993 4985101265185551331 14418818503285675651 9043915895422527930 9665698515344065873 3011305487208664409 123
next_genome_id: 10100
next_species_id: 143
threshold: 6
innovations:
  next_node: 16
  next_innovation: 38
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 37], [1, 12, 26], [1, 15, 35], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 29], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 11, 34], [3, 14, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 11, 24], [9, 8, 21], [10, 7, 23], [11, 5, 31], [11, 6, 25], [12, 7, 27], [13, 6, 30], [14, 6, 33], [15, 6, 36]]
  splits: [[1, 6, 15], [1, 7, 12], [2, 6, 13], [3, 6, 14], [3, 7, 10], [4, 6, 11], [4, 8, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.020544895918607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4053447477124394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7416120639939532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.954589788170958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02924108350794219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5074558009997252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8757581268660765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06221608771414322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9156514356080782, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14105179227823172, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9423103339973862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9534859056186034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45713950206319076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.996024965462126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9521916974779482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2247668256190143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8259857395238513, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3455821170617258, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.28513083264275035, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.020544895918607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4053447477124394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7416120639939532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.954589788170958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02924108350794219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5074558009997252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8757581268660765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.38138830955964065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9156514356080782, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14105179227823172, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9423103339973862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8025757774798767, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45713950206319076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.996024965462126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9521916974779482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2247668256190143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7431161394722071, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3455821170617258, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.28513083264275035, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.497837737891357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24549803726726382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4053447477124394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7416120639939532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.954589788170958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02924108350794219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9403366975733579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0915635281626783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06221608771414322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.319443159597714, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3855475007728335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9787604265764345, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9534859056186034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45713950206319076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3464861479885326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9521916974779482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2247668256190143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8259857395238513, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.19055691935641828, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.28513083264275035, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6955803137707621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4053447477124394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7416120639939532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.43820577283896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5063469024153784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5074558009997252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2964533692364818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06221608771414322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22842547707991212, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14105179227823172, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7178111044246722, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6779691479376755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7036476477468889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9884275879999986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5397137958540734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6427216973635845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08440493159228413, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3455821170617258, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.8865229017704284, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6955803137707621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.495619354267459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7095995497935287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2095621720995373, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5063469024153784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5074558009997252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8757581268660765, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06221608771414322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6771832604225854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38160740162071705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.354769031755129, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6779691479376755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7036476477468889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.048288788116972, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6966602804056619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2247668256190143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8259857395238513, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.15123424963756832, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.8865229017704284, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0497784358917133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.9460454886180427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7416120639939532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.954589788170958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5063469024153784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2531119739238918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04793214898219633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6852022660442201, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41435246056057196, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.021963288222030697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2843247132160154, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.896817551089453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7036476477468889, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.996024965462126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9521916974779482, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9973406293866582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8259857395238513, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3455821170617258, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.7673135488422136, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8432290248718307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7471602734241809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5988825167095395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45014785721224815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5131897694558105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24087070942370398, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5512978951847154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8432290248718307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24151624514681602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3253313080370872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09279343630114545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18449229775222264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.749170030062073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.41073593579808665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -1.7332653691239035, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22258081795022283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8559494838210903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23485053919483478, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4973431752850921, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4693736090757048, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13060017631469073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45014785721224815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3555116658230921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.06515275963449524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24087070942370398, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4502289736495879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8559494838210903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13060017631469073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2470371672428573, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6180474288231932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14523842192854536, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4650638945163368, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4808675821973596, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21178921464285091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8432290248718307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7471602734241809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.059419270420549446, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4409488558290151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6642105596800169, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5988825167095395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5664874476444662, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5131897694558105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24087070942370398, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.052532627998879144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4502289736495879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.1842015205611016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.329508494615059, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8818429257155097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6016372736778834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0386667415980313, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3359987132777589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.843179656840952, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5512978951847154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9265747249554513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5028111650601406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5425820155397918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18449229775222264, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7760147871005565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.45014785721224815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7569504711982187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24087070942370398, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.07373724874334758, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.843179656840952, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6855404398605294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8432290248718307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5028111650601406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38822645180501086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9420000384137885, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.8785742193278601, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9354881935158094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24610944295810122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.5131897694558105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3584836033389133, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4502289736495879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3286536487975085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09681857540993077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3390363661114804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25526794995866275, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03720426609733804, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13060017631469073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2702960462236416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7756373630179063, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8572832637638801, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7569504711982187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4650638945163368, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.843179656840952, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.907219800167407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.894604554365537, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7168029033547652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24419555287272954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9900608287963186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13060017631469073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6180474288231932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9482547465851279, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4650638945163368, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5106416681101624, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8432290248718307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13553301469247686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7471602734241809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31499225782239354, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27313680930700457, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4290195827503966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16931022572153265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07472499283697187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.8214085559253956, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24087070942370398, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4650638945163368, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.804680020669834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8559494838210903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016733715261936455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7471602734241809, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.30654211984089585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5988825167095395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43149862841706416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47405934221972057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6180474288231932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3235245479259, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3206976556601142, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4502289736495879, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4695905487879366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6872545932207634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8559494838210903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7342482617109343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1855691209621868, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2650442791440437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13060017631469073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3661045459792844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6180474288231932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6095009108472824, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4650638945163368, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7867028394012305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.525855145297728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.415026059215782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11027466613602338, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: -1.3311793435748762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15390749265457448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44156241804953156, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3071745490927436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6180474288231932, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8795419823898026, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3815628878808277, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9346035268599472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.013449907823204, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1537549150542628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4695389715301803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1458903802754086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.85359799688857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5178067522213912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3031523118292629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38710029695246867, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.1184189811823617, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4876579746973277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4618896052796841, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6420009865656613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0100238508889339, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2607409192933907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5926154768874768, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1161716847620382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6249653384423675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6256506876794472, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.15275434781896002, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9346035268599472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3877439278135133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7515536655684559, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.858325720577123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4695389715301803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8455115947999312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2354449337057258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07140301927923065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31013165183570623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20778332361609803, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.4050313564647854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0350225451034056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20174139065866736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7439915728531403, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1952210510112031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6283924591270347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9159022951434004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1161716847620382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3318469870996377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.5775387531050885, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.15275434781896002, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9346035268599472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7621254489624161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6046213821744426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3976966240193716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25161791921846266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.85359799688857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5178067522213912, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8104210181671736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20778332361609803, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.6973376266278994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0350225451034056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20174139065866736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6420009865656613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1952210510112031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1700424782428391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005621351530923024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1161716847620382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.800660759383607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.9150887229693763, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.09131393164764554, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27001562225721476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9236159465320423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5548645212758039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3976966240193716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8455115947999312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9527780554364405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07140301927923065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09615382016163272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06372299857813155, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.4050313564647854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0350225451034056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20174139065866736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6420009865656613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8693073723139138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2607409192933907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005621351530923024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1161716847620382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.020621901865178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08773247704359255, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.011437462886348504, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.15275434781896002, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.622320433726773, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7621254489624161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.329786545003179, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3976966240193716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.492373289750944, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514526508599252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45089391693541153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31013165183570623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20778332361609803, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.6973376266278994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0350225451034056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20174139065866736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3011812177569939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0772037000046475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2607409192933907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.005621351530923024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0691122563877278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8651537873343806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6256506876794472, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.15275434781896002, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.757797765516174, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7621254489624161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.858325720577123, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3976966240193716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0396444590927296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9527780554364405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6196349062968576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31013165183570623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05659432038839424, enabled: false}
      - {innovation: 10, source: 0, target: 7, weight: 1.6973376266278994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0350225451034056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6234108849798394, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6420009865656613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.975547439262133, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2607409192933907, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5335405360380567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42018154211017156, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8651537873343806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6256506876794472, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5158687837140807, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45235516660253483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.08199729712124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2777966648449254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46483514510697743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249533314141662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4125226357123617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.005103435757385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.797744547908914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7319297221344603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4729352774423745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8392906972939778, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8311333606011995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03590468594407148, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.19594492703432326, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5487316181242745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0162677272115983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.639540279039829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.984283283478847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0149286186080555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6901507804656873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0366535944148842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3982953058216987, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3920190599009765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2305815245911804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.516599316296435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.797744547908914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7319297221344603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2833169177214128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23753334331258658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5465791860873505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3011945662763766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03590468594407148, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.19594492703432326, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45235516660253483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6947895901419066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.08199729712124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6130436897192846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46483514510697743, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0634073338833272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8043313828248797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1018268310764414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.223727472731484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.068771103951451, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.060734969517848625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0280977279211623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8681792809331074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4063355125497523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4599375341796785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34494104466578673, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.3296794424473473, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4462080574278349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.984283283478847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6130436897192846, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.041274046457835056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0634073338833272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4027091376341783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.091736385085628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.819302509919039, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.060734969517848625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0295448703982126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.858604719708058, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8498592299330199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5075964494764005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6117437377967198, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.9994649043688781, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0302766007785857, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45235516660253483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.984283283478847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8163673012028446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3088262692110224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.249533314141662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8043313828248797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.091736385085628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4441435991433385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.060734969517848625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4729352774423745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14901778484149597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8498592299330199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8311333606011995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6073005703127109, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.3102635220526946, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.460552517443715, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.00805673260182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7284501819728804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44023295048880745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18957718640186655, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7107249735494336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8043313828248797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.3685615730274625, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.4037547516543327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.060734969517848625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3721149476623995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23753334331258658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1257556324404234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5075964494764005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34494104466578673, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.3102635220526946, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0302766007785857, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45235516660253483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2054822013833986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.984283283478847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1928743883158917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7460350962577855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0634073338833272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8043313828248797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.091736385085628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.502282581975643, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5400474668639152, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.0295448703982126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23753334331258658, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8498592299330199, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.5075964494764005, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34494104466578673, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.4752950495910352, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.024382430327275523, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8257424162481624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0117346408471994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1525053254662547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3689575340422628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.759712435117605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0611124786702393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9925327907916082, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4962403069753065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10912836938473089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03815075152488223, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15344872825114064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.498966510288818, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7280237101532525, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -1.97822084122831, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.804046449379422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13448331439023034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2708008685733284, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36727273888933576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3689575340422628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.759712435117605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0611124786702393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4151345369326953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5151573201049584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.006433008110327626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20090859273084888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44333250723878836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6456930705933313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21315907170609888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41975061088521226, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -1.3950332236430463, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.804046449379422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13448331439023034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.541266122963354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8241989644988066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9209899079993416, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.759712435117605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.331372005908603, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4151345369326953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5375319053721593, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7933233858303552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.061755936864759796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44333250723878836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6910735981415728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21315907170609888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7280237101532525, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -1.3950332236430463, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.804046449379422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13448331439023034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1525053254662547, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3689575340422628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.041172138269062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7985709765867839, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.759712435117605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0611124786702393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4151345369326953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5151573201049584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10912836938473089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44333250723878836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6456930705933313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21315907170609888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5985859247188323, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -1.3950332236430463, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.071408586253649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13448331439023034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6935198345315796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3689575340422628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.724701189720479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0611124786702393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.4151345369326953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5151573201049584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3105178139315916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8613811280932127, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44333250723878836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6456930705933313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.441151835893256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6686721895526212, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5917157238080589, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3180172025869832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13448331439023034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3240425150107615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1449096229087543, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3689575340422628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.759712435117605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0611124786702393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9182837374369393, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5151573201049584, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3388673460789031, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44333250723878836, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6456930705933313, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14942297421838757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7280237101532525, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -1.3950332236430463, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949006168437527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4267020997794351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8219436339566847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0957630303457111, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.963021118735921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.814443929419416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.41788400421098615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6650564669411096, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9820368219258584, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6118716614001314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4010228253245982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0957630303457111, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.5831358748033486, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6012955536741952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4104852527747247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.769093267860127, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.926165166312352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1258014752213978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42802090217943745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8619281920484039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2355905364722777, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6874870903595913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.9563929854363367, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.160117034931766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49173836036039253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6781810109234709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11431761392418566, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30890142407038346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1330780254198336, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.777075207537691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0463128500110675, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7333186555149587, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.06184668418728109, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949006168437527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4267020997794351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15104869953974642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8219436339566847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7571113009686479, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.388770287942882, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0957630303457111, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.4979015922216268, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0499749656975255, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4267020997794351, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2554170050613539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8825395969220435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0228318043492495, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.283815494731174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8219436339566847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7331599375734124, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0957630303457111, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4104852527747247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42802090217943745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.382818912272535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9658425644642976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6874870903595913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.9854809292273075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8219436339566847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.035464213472129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.775727588336257, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26036500124705597, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.4868409983203625, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25850148336597756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46480777133902795, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3296843449477405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5996069096703415, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.050337338089037995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.519559228013176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23045462614452752, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.9889221259424004, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1121735214351014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2431975650694276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5924308437866979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.017616222141537907, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.382818912272535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6782817660481245, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6874870903595913, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.9854809292273075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0431825630397014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48957854201899903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4649746157902436, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07849041595303308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.30890142407038346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1509121936236935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0463128500110675, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3238999712283464, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.10467857074178626, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7949006168437527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2282371507285295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7558448931312818, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.103951133146861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6529281083104381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.7399450231859337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.5239587864748507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9459121712113243, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9240717513335222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6830896424246489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7097980387906107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.448025376410152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4144750242479819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1890659693423655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16826887740186908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.264778541687595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7000600126032035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9729625326736038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49254994844723693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2721390989251131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05618220521621228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3786954448126618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6406739040367602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.548649555732977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.1561763545470079, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0046442827070994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03547291479386716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9240717513335222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.99691071701631, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6830896424246489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10068506223077134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2044541422447388, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7700470614356849, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6002943767841967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29838188124202863, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3128547017316092, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.949378937131251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.357832203899605, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.3382250238498166, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.7362464285562007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1449320397888563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6732945639579206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5415042913336898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7097980387906107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09812340116835983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.506935429105784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.265501506461251, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0046442827070994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14242432293741317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4212611105859169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4135040066862138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1573994291610774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0556443782513543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10068506223077134, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.17295667128302938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6828308002594468, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8172438547364895, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2536458948358546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.949378937131251, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.55574574484402, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.3031665440869147, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.392177543528629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2962920478062987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9073316539945975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42622134471510525, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07402340718774758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33202921058763446, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9373604262728428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2536458948358546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.448025376410152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5306294183110412, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.28159132937941944, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30121766026128616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.574922800805353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9866571771702088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9942382080343632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9240717513335222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6830896424246489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6541792385589192, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9058205626817855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8236289724591757, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7525358890406653, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6420344129637348, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.448025376410152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5409314585605793, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8066693197387454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8787443683476224, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03674496222876622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7302082235503806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9760605170866876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7097980387906107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06711684083897211, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0454706414685009, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.166269578080802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.32556502113382, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4144750242479819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2943197931881578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.642389125265233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8324447393782821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49254994844723693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3941639300289677, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19179881508136631, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08085392013695732, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.43204757795707205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6164177816805863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.845903790839981, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0286811242744527, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2814814617402428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4773586086756862, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12916316434481445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.121888105217384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.632779452500822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5897306452436291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0701647914356514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2457655902963193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7097980387906107, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14341360445111473, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5787746967200432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9384474179995261, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.00870438802583, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.04740613436886354, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.42069253348979097, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1011944216129372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.934862325065069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6728072354224246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.3014509495728577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4911417091061823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0031801362256258237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1120161554976145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4964605416116154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.259751961888509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10822843506092017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.797744547908914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3349083209967727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6016205157462006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27251577510572855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.751072866458041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7879855533518396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8311333606011995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7240617203274828, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5588583165956269, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3643982503657082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.934862325065069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8731326940387525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.585354212268445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7001059227078769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0031801362256258237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3566833496943649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1120161554976145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4082280950468568, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.367042099268116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10822843506092017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.797744547908914, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3349083209967727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6016205157462006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6686659591490383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4067265469683572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5307963296026785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2615714429789793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7240617203274828, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.5588583165956269, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1011944216129372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0898511903359043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8730149132489509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.585354212268445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7001059227078769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08560725922983037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3566833496943649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3826950504996347, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3978737534688982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.259751961888509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10822843506092017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5116877879421122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3349083209967727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9063780325053717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.27251577510572855, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4067265469683572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5684518652561945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028844636829453707, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34378005846943416, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.17978382350848687, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1011944216129372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0898511903359043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10203006023160888, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.8912637467008797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7001059227078769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038099132799984246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3566833496943649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0621898396501672, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3978737534688982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0620918244063695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2226380592032387, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5116877879421122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4034215568595598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.545351457821484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.675602839074908, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4067265469683572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.29468989460621375, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2615714429789793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.056793055686720884, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.23192383178124387, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3865187004217314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0898511903359043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7413301232389842, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.585354212268445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7001059227078769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038099132799984246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3566833496943649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1120161554976145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3978737534688982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.259751961888509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20455121928918987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5871606271078427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3349083209967727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3907995601133796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7315057962295379, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.284649471659295, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5307963296026785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2615714429789793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.056793055686720884, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.17978382350848687, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1011944216129372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0898511903359043, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8730149132489509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.585354212268445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5623971592834247, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7001059227078769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.038099132799984246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3566833496943649, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1120161554976145, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11304544676293526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.937749278987642, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10822843506092017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5116877879421122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3150399702092739, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9063780325053717, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.058437093737255086, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4067265469683572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5307963296026785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.2615714429789793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.056793055686720884, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.17978382350848687, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.781100919673067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42932385748172447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7255331909180975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769918218025154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.422740756835151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24990810191265322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14933595501342217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780395084164978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1975162582176244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7563981981361829, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5814451238590378, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.781100919673067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42932385748172447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7255331909180975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12701650062185132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.024094033158451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.506183944070365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1405558442903856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22409775189017248, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14933595501342217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780395084164978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1975162582176244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7563981981361829, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 3.0948700583609536, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5955525498228869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8071351404799396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.795191593896973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.111765143051624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2406358096163603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0889615546165987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.34343626574523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.927227353502055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2818851207893427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7126885454413068, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.187968398029364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3642167311778014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13398611218251377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08674317851081426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346401299171605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.586088000463903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5627860559827487, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6603596509121052, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.053436515396511, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0084230234307732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8071351404799396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.795191593896973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41935618034223077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2406358096163603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0889615546165987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.34343626574523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.116317392634928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.939230963103258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2613103328623798, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.187968398029364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2728731017222046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.041943569762596125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32435103406426846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346401299171605, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.586088000463903, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.719507154156732, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6603596509121052, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.4336729504604397, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8071351404799396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.982261407067958, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8224274622962671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5294562209684157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0889615546165987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.34343626574523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7126885454413068, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.187968398029364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24990810191265322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13398611218251377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32435103406426846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4392045485857192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.550327873206351, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5627860559827487, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.17294726297376883, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.8674496829623408, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0084230234307732, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.795191593896973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0000317870604392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7255331909180975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769918218025154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.34343626574523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8705337151425674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.187968398029364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2728731017222046, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14933595501342217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32435103406426846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780395084164978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.108299070524318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6603596509121052, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.8043629643414554, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20099908135105904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.781100919673067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.49869933677377687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7255331909180975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4769918218025154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0250031811853835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.422740756835151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7688078380146905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24990810191265322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14933595501342217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780395084164978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.7673053120310303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7563981981361829, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42662391392604015, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.781100919673067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42932385748172447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8692413816997768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7857716086319206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7679416560197843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.939230963103258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8645779351727194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4178080642045947, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24990810191265322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13398611218251377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32435103406426846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.5809172396801436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -4.738973378154217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7563981981361829, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.923449745661594, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7258015318604688, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31582566453619515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.0071610659652634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42932385748172447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2406358096163603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0889615546165987, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.939230963103258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7126885454413068, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.422740756835151, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.694372732447706, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24990810191265322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6980850937312348, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.947392358263982, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0780395084164978, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.1975162582176244, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.7563981981361829, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.3380771194203733, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48500202214026666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.336412109791301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.434442700956836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4521854049949661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25949097436607227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4217380315420045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7298099225228792, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48500202214026666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27489445683197355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3849241009755437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.285982785470982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8608975357122206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25949097436607227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1574346060716144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1981640524928268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30404893315625026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.075581867323806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02678340811023694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7466710680031802, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3561620899458072, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.4902055479873186, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2881442819375717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.336412109791301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.434442700956836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.011636521324603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0470741016298875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8983768403382904, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.26359328113520064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1981640524928268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9018961731479433, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5713773943079061, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7298099225228792, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2881442819375717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27489445683197355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3849241009755437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1498174515460411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0942169338699475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3335813813343238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0470741016298875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25949097436607227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007422570585030153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9915460854143515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1775012728716958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.64824733906296, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3561620899458072, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.4902055479873186, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2881442819375717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27489445683197355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7649442294949893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8749719195967673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7550057692720424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.528450055368358, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.62682970777918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5077409628307447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1981640524928268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.045037100449689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.728608951174341, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.276225963273307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6323726703380248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3561620899458072, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.4902055479873186, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2881442819375717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9879688257098737, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.434442700956836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8761248785404074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4521854049949661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0470741016298875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24613216036643865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29543062579381113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4217380315420045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.06769493722021946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3357163119988362, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7881201923533125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0316515146851406, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3268950541251936, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27489445683197355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7642189706135558, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8749719195967673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1310046786518844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3340529077187686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8608975357122206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0470741016298875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7977561932203674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29531569666325486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22731850992300864, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6390744203775336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.036368809520782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6400011871573894, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.4902055479873186, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48500202214026666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4372501820682983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.434442700956836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6170101428261194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4521854049949661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24776860147938334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0364968448583203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0741300971064671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4018651175320535, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7196640001180153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7098356801376104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3849241009755437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3012605820676522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4521854049949661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25949097436607227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4217380315420045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8589658291881115, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6243388333833084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7298099225228792, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.2723152075882511, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48500202214026666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6268900124072021, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3849241009755437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3757895833128533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9838350025187744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.31162841018966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0470741016298875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.25949097436607227, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1981640524928268, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0021384011290855875, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7298099225228792, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48500202214026666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.336412109791301, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0865605847359432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.8744844411187906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5527090092989098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4521854049949661, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8661947079382712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8001444707222218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46957653464583604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8207044020158779, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5300086902444041, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4548067841368564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.481554853922291, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7298099225228792, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.723871504508094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30911376798250245, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2343985300726747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36893986528486855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.06160851205675616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.8260550027324447, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.31042999765401674, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.8515003977147235, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38794368714628336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4095175733152872, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.037272878056949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3934914931223044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26435989605086607, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2064570825664496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14152029338770622, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.436401565973014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37764487030535643, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0036715114692114637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.037272878056949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6341404156397097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2862873485998123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38794368714628336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8899548315035641, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.4479189234831535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20064012363281228, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0673355024326017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16927142786500216, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.2716062961296646, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9038956342417845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2832258871229367, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.037272878056949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07679951427673079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.463520805039436, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.6075669810223956, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.6480750221568419, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38794368714628336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2023647849100025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.866726379023906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4250656532020932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4818567283057198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3995703692491475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6065876085984386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6610762510612584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.037272878056949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48044845327123875, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5900860953026439, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1208756139880744, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.0937847853924332, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5835745440389006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3703945736431593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.790455073101037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0947910650285921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2521880273079042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8950137429916796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0466732950498225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8216156106665716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6660704913409798, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.21036873125609695, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4010011738007385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.38794368714628336, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.821070392138366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1850244868946357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.037272878056949, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5274229423096939, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03609129730652749, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3717662555972763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3688728751132624, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15532513017980154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5482608022024101, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: 0.02136767459849892, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5733318402547734, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6845798371716664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2014604385742849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.377215827911835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9210127299227318, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8251203599722157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46669588029306974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08707156304268573, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6968489550245192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30287614840478805, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7899420450497122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3150503213009246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8545883563207872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.1798947146361445, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16738596677417977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5924460408056692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.9754779987549249, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10978622568753271, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6845798371716664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.1252876212277685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11354355740468969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.529898175631294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6336908190986779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.1929256433717583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8251203599722157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16738596677417977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4694824622832443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23615933621887175, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.47641640518378975, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 0.18476076491505333, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2442446969514217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6845798371716664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2014604385742849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.0559813705761094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3829477495900715, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16796728868497723, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.028714453267232, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04514077279692444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.267467096914716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5484545898001453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2081952340132225, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2139168659530766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34158915256887745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.936785389532797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8251203599722157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16738596677417977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.025020839269903894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4934446632771444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9386020487302131, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1729233161128794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.166089218092256, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6968489550245192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.23733962166077666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.516980220587988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2014604385742849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2381509123987997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7349047842534722, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.061453143484731, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.20285227625222035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0404364641381878, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2058716315354812, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2152704351265005, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.3676866817598468, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
      - {id: 11, kind: hidden, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6968489550245192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6845798371716664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2014604385742849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.734155601677908, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0171366611036428, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8251203599722157, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.77379020202239, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16738596677417977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8758423751373208, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27259262880652524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
      - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
      - {innovation: 25, source: 11, target: 6, weight: 2.5946954706192797, enabled: true}
species:
  - id: 88
    best_fitness: 8.375803246125079
    last_improved: 87
    created: 68
    members: [10000, 10001, 10002, 10003, 10004, 10005]
    representative:
      id: 9900
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6955803137707621, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1869603202940242, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.495619354267459, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7095995497935287, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.954589788170958, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5063469024153784, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.5074558009997252, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8757581268660765, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.06221608771414322, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9815400863156674, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6771832604225854, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.38160740162071705, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7178111044246722, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6779691479376755, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7036476477468889, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.048288788116972, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.9071526329311637, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9521916974779482, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.2247668256190143, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8259857395238513, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -0.15123424963756832, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.8865229017704284, enabled: true}
  - id: 92
    best_fitness: 10
    last_improved: 84
    created: 71
    members: [10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019]
    representative:
      id: 9907
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.3887915534005413, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6762576275541428, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.33777168827534454, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.830898241653605, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.9513400445617832, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8559494838210903, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.041849872277558, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.34145744325722754, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8979199406000777, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.45193905214786156, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.24135937696232634, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.20843535227679127, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.272319775535858, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5988825167095395, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2519232660280017, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8263978376848036, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.45014785721224815, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.7708443111343972, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.40617093509543223, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3184278343127763, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -0.3012267604364266, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.5306713467694151, enabled: true}
  - id: 96
    best_fitness: 10
    last_improved: 88
    created: 72
    members: [10020, 10021, 10022, 10023, 10024, 10025]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9346035268599472, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4782857528300029, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.013449907823204, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.032834225734482, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.4695389715301803, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.8455115947999312, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9527780554364405, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.07140301927923065, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21716603080220837, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.348517565868972, enabled: false}
        - {innovation: 10, source: 0, target: 7, weight: 1.368832567850206, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.1724933047336354, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.11702324391138422, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6420009865656613, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0100238508889339, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6573108774638365, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.5926154768874768, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1161716847620382, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.8651537873343806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3877561888348122, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 0.6256506876794472, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 0.15275434781896002, enabled: true}
  - id: 102
    best_fitness: 10
    last_improved: 88
    created: 74
    members: [10026, 10027, 10028, 10029, 10030, 10031, 10032]
    representative:
      id: 9939
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4462080574278349, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9736276710358743, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7774094937735854, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.1772060106101176, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.984283283478847, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.6130436897192846, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.18957718640186655, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0634073338833272, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.7729487187480895, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8043313828248797, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5672503842863377, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.091736385085628, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.797744547908914, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.060734969517848625, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8779198081059617, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.0295448703982126, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23753334331258658, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8498592299330199, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.5075964494764005, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.34494104466578673, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 1.3102635220526946, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 1.0302766007785857, enabled: true}
  - id: 109
    best_fitness: 9.79261500275213
    last_improved: 88
    created: 81
    members: [10033, 10034, 10035, 10036, 10037, 10038]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.8697595899606052, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.955809648558122, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5266340862249299, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1551230262749472, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1525053254662547, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.5273676264088047, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8521071882651066, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.483364951798229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.34179294577576114, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.65144293097563, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.5046792883094025, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0330652836628862, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.671199571037184, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.024403535198803616, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6570962803872857, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.37734829541237697, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.34472927777220363, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.10470270927523148, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9563135879926754, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -0.9984044008554074, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.7985989229170941, enabled: true}
  - id: 120
    best_fitness: 5.958532730499869
    last_improved: 91
    created: 89
    members: [10039, 10040, 10042, 10043, 10044, 10045, 10046, 10047]
    representative:
      id: 9946
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.49549528654750663, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7949006168437527, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.63336418174048, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.7559204860054805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9470968334014813, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4267020997794351, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.739161425526528, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.284017521685613, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -4.175233856025399, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 3.102304769211809, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.37712881272860255, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8219436339566847, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1803368287746399, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9851567420056467, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7133422652081154, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.5790947792084804, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.0957630303457111, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 1.0890242316942105, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 0.6772613675357584, enabled: true}
  - id: 121
    best_fitness: 8.375803246125079
    last_improved: 97
    created: 90
    members: [10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057]
    representative:
      id: 9970
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2964025958704708, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.75728814983641, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.28887359505090027, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.521466066480412, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7780811238957143, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.2402279829581158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.1435549245828782, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.1235824266260688, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.6830896424246489, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7720107420077759, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.24959510757454326, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5851968409475709, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8896961120694182, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.026816985342902555, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5632360702925683, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5890945075158244, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.01338172546139986, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5025348737888291, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.297648518847569, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.1547006893559306, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 0.9873999955681529, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 0.8263686442460081, enabled: true}
  - id: 124
    best_fitness: 10
    last_improved: 97
    created: 91
    members: [10058, 10059, 10060, 10061, 10062, 10063]
    representative:
      id: 9974
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1011944216129372, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.2228988874656, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9480168798293165, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.3014509495728577, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.0533704852412407, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4911417091061823, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.0031801362256258237, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7610887512232796, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.1120161554976145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4964605416116154, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4431233193760753, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4588444630810911, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.875140691729027, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9865656486478653, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6016205157462006, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1967959647951179, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3105382219243971, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5307963296026785, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8311333606011995, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2239041887942338, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 2.304284144734675, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.5588583165956269, enabled: true}
  - id: 128
    best_fitness: 9.980597871865767
    last_improved: 96
    created: 93
    members: [10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10093, 10094, 10097]
    representative:
      id: 9983
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.18115394972038906, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4592068215561231, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7765893116996353, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.795191593896973, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.089404187869465, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.7275756137096567, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4769918218025154, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4673685619381287, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.222478688318106, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5743849364449425, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6452813177896621, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.14933595501342217, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4891716351506552, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0944981833712473, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -4.586088000463903, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5627860559827487, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 0.8692097227599211, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 2.8643099279267017, enabled: true}
  - id: 132
    best_fitness: 6.751606492250157
    last_improved: 99
    created: 94
    members: [10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083]
    representative:
      id: 9990
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.02302410960797398, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.336412109791301, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.3849241009755437, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5220094314158423, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.6940553116742283, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4767950847382418, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5369260680649297, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8608975357122206, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.525905707740752, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.879203790403734, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3565629613410741, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1981640524928268, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9412359298915598, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0050408314865895, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0684161128496674, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.716608117218193, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9220782996862396, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.1404813941088172, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.2877170868487433, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.28558273124320543, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -2.7316649898269407, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 1.0300004143893662, enabled: true}
  - id: 137
    best_fitness: 7.704275155844154
    last_improved: 97
    created: 97
    members: [10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092]
    representative:
      id: 9996
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2267761741606296, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3532712558930713, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4064529463893528, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.38794368714628336, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7145197388731446, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.520334441632788, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.44234349867382194, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.5504495053680336, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8612606672474838, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8691930119197668, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.3049119580514745, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.266327145230858, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.8495985681808156, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4022328949946714, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.23148773821649843, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1407076938457783, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5446829214815612, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.033192839699081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5722410978118447, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6600672700938367, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -0.3024898157665966, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.032150351978261715, enabled: true}
  - id: 140
    best_fitness: 1.5317513673061034
    last_improved: 99
    created: 98
    members: [10072, 10095, 10096, 10098, 10099]
    representative:
      id: 9998
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6968489550245192, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6845798371716664, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6460661104142169, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.181171863768196, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.2014604385742849, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.377215827911835, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6238179326991262, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5918529958367262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.025536508174259, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.069370301649832, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.706348273556444, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.8251203599722157, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.07796947740777982, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.16738596677417977, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.49911869657157154, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.40793113966993255, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4486296392184523, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6310914432625196, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -3.443764800361933, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.095079809206441, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: -0.5533762750882623, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: 2.07216755663761, enabled: true}
  - id: 142
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10041]
    representative:
      id: 10041
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
        - {id: 11, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6012955536741952, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4104852527747247, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.769093267860127, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -3.926165166312352, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1258014752213978, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.42802090217943745, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.4154005142675534, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8619281920484039, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2355905364722777, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.03891247413103585, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6874870903595913, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.9563929854363367, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.160117034931766, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.49173836036039253, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6781810109234709, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11431761392418566, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.30890142407038346, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.1330780254198336, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.777075207537691, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.0463128500110675, enabled: true}
        - {innovation: 24, source: 4, target: 11, weight: 0.7333186555149587, enabled: true}
        - {innovation: 25, source: 11, target: 6, weight: -0.06184668418728109, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 529
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25481116597574016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5262338356880054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09757019231092379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.36269475092707726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2982037724341611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4929355429478416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8804660115951266, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7333047777808005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.13103517062812786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27046243662747216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0121293688582984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.051055790303973336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5793039390129671, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5737677433318218, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16266294128208614, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.056935666565536835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46344399550999404, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4353020602128035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05081238862887316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08519901052762391, enabled: true}
history:
  - [0, 1.0199992249391605, 0.018390358096070914, 0.1266205329284565, 0, 1, 3, 6, 20, 0]
  - [1, 6.9369122410378905, 0.0891037783790164, 0.7015696609920904, 0, 108, 5, 6, 20, 0]
  - [2, 6.9369122410378905, 0.2951718042067268, 1.1219964932632565, 0, 200, 8, 6, 20, 0]
  - [3, 8.32894891315426, 0.8556673359449495, 2.001073252964461, 0, 398, 6, 6, 20, 0]
  - [4, 9.943922038360654, 0.774330428283668, 2.1486235474047906, 0, 469, 2, 6, 20, 0]
  - [5, 10, 1.2927481076985474, 2.7683414282602974, 0, 529, 2, 6, 20, 0]
  - [6, 10, 1.1916754101244513, 2.663798807113449, 0, 635, 2, 6, 20, 0]
  - [7, 10, 0.74627841876867, 2.0659011648423715, 0, 700, 5, 6, 20, 0]
  - [8, 10, 0.7005478229297701, 1.5805089337027642, 0, 809, 5, 6, 20, 0]
  - [9, 10, 1.2461733825244612, 2.1579427343796684, 0, 900, 5, 6, 20, 0]
  - [10, 10, 1.215210175564634, 2.012575164691537, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 1.5924566181587394, 2.5862481263506165, 0, 1100, 6, 6, 20, 0]
  - [12, 10, 1.347428402817196, 2.3642970944839083, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.932434285052389, 2.866186081201154, 0, 1319, 4, 6, 20, 0]
  - [14, 10, 1.5281341802807273, 2.523172459258688, 0, 1424, 5, 6, 20, 0]
  - [15, 10, 1.7126224552288716, 2.3940606532976245, 0, 1525, 4, 6, 20, 0]
  - [16, 10, 1.698119667458662, 2.598411803731113, 0, 1630, 5, 6, 20, 0]
  - [17, 10, 1.6132512303504651, 2.5696693247523434, 0, 1735, 7, 6, 20, 0]
  - [18, 10, 2.126494918456381, 2.67911792036924, 0, 1809, 7, 6, 20, 0]
  - [19, 10, 1.3652065187966052, 2.4335429734050917, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 1.8047832603284366, 2.758034771041643, 0, 2016, 7, 6, 20, 0]
  - [21, 10, 2.004460696220894, 3.0767191546327273, 0, 2110, 6, 6, 20.01, 0.01]
  - [22, 10, 1.6318888578548465, 2.854026195793631, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 2.3245124653317952, 3.5516062190827298, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.403502967928158, 3.20904318467908, 0, 2400, 7, 6, 20, 0]
  - [25, 10, 1.1744874950570148, 2.529084474718333, 0, 2500, 8, 6, 20.01, 0.01]
  - [26, 10, 2.196557963474648, 3.083472241557697, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 2.0540823982864307, 2.9164665560831495, 0, 2700, 6, 6, 20, 0]
  - [28, 10, 1.55132988396558, 2.822525021398788, 0, 2800, 6, 6, 20, 0]
  - [29, 10, 2.7121312154392756, 3.4886780447290375, 0, 2900, 7, 6, 20, 0]
  - [30, 10, 1.9091415704711476, 2.875895982776616, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 1.5720026082926868, 2.7390864956999925, 0, 3100, 9, 6, 20, 0]
  - [32, 10, 2.318024820442466, 2.9811621831885096, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 2.0816681954431946, 3.049682041260649, 0, 3300, 8, 6, 20.01, 0.01]
  - [34, 10, 1.8801515143874619, 2.9706479712394813, 0, 3400, 7, 6, 20.1, 0.07]
  - [35, 10, 2.0811112655272606, 3.1456310576907676, 0, 3500, 7, 6, 20.05, 0.06]
  - [36, 10, 2.093365512889791, 3.0909832470441687, 0, 3600, 9, 6, 20.07, 0.08]
  - [37, 10, 1.850844678719546, 3.003096616032467, 0, 3700, 9, 6, 20.2, 0.17]
  - [38, 10, 2.3392620384324117, 3.268127597308515, 0, 3800, 8, 6, 20.27, 0.23]
  - [39, 10, 2.086003371545808, 3.3069050611281043, 0, 3900, 9, 6, 20.25, 0.2]
  - [40, 10, 2.0245607706720965, 2.9239018170671582, 0, 4000, 10, 6, 20.16, 0.21]
  - [41, 10, 2.3763058050675157, 3.014553673890492, 0, 4100, 8, 6, 20.52, 0.54]
  - [42, 10, 2.2047848493012894, 2.9415198252891153, 0, 4200, 7, 6, 20.67, 0.63]
  - [43, 10, 1.8324849379202783, 2.660483684537453, 0, 4300, 5, 6, 20.52, 0.47]
  - [44, 10, 1.6802907329877774, 2.769761043222191, 0, 4400, 6, 6, 20.85, 0.62]
  - [45, 10, 2.043090871921421, 3.135982328203306, 0, 4500, 5, 6, 20.59, 0.47]
  - [46, 10, 1.9499062475822626, 2.593520023455014, 0, 4600, 4, 6, 20.66, 0.57]
  - [47, 10, 2.394528541179376, 3.03887931218496, 0, 4700, 6, 6, 20.65, 0.57]
  - [48, 10, 1.9919971550566884, 3.074032236056943, 0, 4800, 6, 6, 20.88, 0.81]
  - [49, 10, 1.8652032536694034, 2.8836638048426475, 0, 4900, 6, 6, 20.97, 0.77]
  - [50, 10, 1.9022218713171934, 2.5546856018148443, 0, 5000, 6, 6, 21.66, 0.91]
  - [51, 10, 1.787768592698269, 2.688286296421118, 0, 5100, 10, 6, 21.1, 0.75]
  - [52, 10, 1.8044288899803809, 2.7168530811633516, 0, 5200, 9, 6, 21.21, 0.91]
  - [53, 10, 2.256098409841669, 2.7488514027056477, 0, 5300, 9, 6, 21.42, 0.9]
  - [54, 10, 1.811463533965388, 2.525681286901857, 0, 5400, 10, 6, 21.44, 0.97]
  - [55, 10, 1.7676383052330151, 2.644147665914462, 0, 5504, 10, 6, 21.16, 0.78]
  - [56, 10, 1.890735315530357, 2.892169080934709, 0, 5600, 11, 6, 21.23, 0.93]
  - [57, 10, 1.7468430075281043, 2.9880397398200453, 0, 5723, 9, 6, 21.18, 0.85]
  - [58, 10, 2.1055352815317576, 3.3388402676257036, 0, 5800, 9, 6, 21.32, 0.87]
  - [59, 10, 1.533440947981994, 2.931048929179947, 0, 5900, 8, 6, 21.14, 0.72]
  - [60, 10, 1.4722041305116, 2.653648590613522, 0, 6000, 9, 6, 21.29, 0.85]
  - [61, 10, 2.040372818969847, 2.9750135541185014, 0, 6100, 12, 6, 21.51, 0.92]
  - [62, 10, 2.583082842928819, 3.2722561904270973, 0, 6200, 9, 6, 21.32, 0.93]
  - [63, 10, 1.5482379666474475, 2.601895789319915, 0, 6300, 10, 6, 21.54, 0.84]
  - [64, 10, 2.438553866542098, 3.3180314942052127, 0, 6400, 10, 6, 21.55, 0.97]
  - [65, 10, 2.0161401086396915, 2.9815607292578643, 0, 6510, 7, 6, 21.36, 0.82]
  - [66, 10, 2.1185781770232377, 3.0743059739423133, 0, 6600, 7, 6, 21.37, 0.85]
  - [67, 10, 1.468336504591127, 2.6878360125045733, 0, 6700, 9, 6, 21.51, 0.82]
  - [68, 10, 1.9516828091257807, 2.773697621542389, 0, 6800, 13, 6, 21.53, 0.88]
  - [69, 10, 2.1435944225110934, 2.7709974942982205, 0, 6900, 9, 6, 21.51, 0.92]
  - [70, 10, 2.1905155248263677, 2.79099463495808, 0, 7000, 9, 6, 21.63, 0.93]
  - [71, 10, 2.2951941752888514, 2.771184395970727, 0, 7100, 10, 6, 21.7, 0.88]
  - [72, 10, 1.9665953927168858, 2.589224819981714, 0, 7200, 12, 6, 21.75, 0.94]
  - [73, 10, 1.9041605699083022, 2.8468002955264957, 0, 7300, 11, 6, 21.64, 0.9]
  - [74, 10, 2.5325995684023668, 2.9465339425886707, 0, 7400, 13, 6, 21.64, 0.96]
  - [75, 10, 2.4453047989697048, 3.00968170766304, 0, 7514, 10, 6, 21.69, 0.92]
  - [76, 10, 1.8485863674397287, 2.8503546263501676, 0, 7609, 11, 6, 21.77, 1]
  - [77, 10, 1.9313852667425109, 2.8729516020367765, 0, 7712, 10, 6, 21.78, 1]
  - [78, 10, 2.0304424160205055, 3.025037538560101, 0, 7812, 10, 6, 21.83, 1]
  - [79, 10, 2.0422284810816773, 2.7352162627042556, 0, 7910, 11, 6, 21.81, 1]
  - [80, 10, 1.9274340838886812, 2.708134923828476, 0, 8016, 8, 6, 21.9, 1]
  - [81, 10, 1.8286635566409362, 2.7036239911382367, 0, 8100, 9, 6, 21.58, 1]
  - [82, 10, 1.9467895897117262, 2.7714843762939423, 0, 8250, 8, 6, 21.8, 1]
  - [83, 10, 2.04155581124932, 2.820960732608256, 0, 8300, 9, 6, 21.86, 1]
  - [84, 10, 1.8514916870357183, 2.7002463835497834, 0, 8400, 9, 6, 21.81, 1]
  - [85, 10, 2.256511438768056, 3.0593880841599126, 0, 8500, 11, 6, 21.82, 1]
  - [86, 10, 2.389812270926331, 2.9170553138887203, 0, 8608, 9, 6, 21.81, 1]
  - [87, 10, 2.4098734270487454, 2.703804996225122, 0, 8718, 10, 6, 21.84, 1]
  - [88, 10, 2.262345872395387, 3.206788389840369, 0, 8814, 8, 6, 21.83, 1]
  - [89, 10, 2.136479949828469, 3.031467425221527, 0, 8909, 8, 6, 21.67, 1.01]
  - [90, 10, 1.959691881908068, 2.914601532687001, 0, 9016, 8, 6, 21.7, 1]
  - [91, 10, 2.2175918544322872, 2.92091978625163, 0, 9109, 10, 6, 21.74, 1]
  - [92, 10, 2.2223815352694523, 2.962558748772281, 0, 9212, 12, 6, 21.75, 1]
  - [93, 10, 2.4505298932112827, 2.9314132738227916, 0, 9312, 12, 6, 21.85, 1]
  - [94, 10, 1.9664387966284371, 2.6366754661792253, 0, 9408, 11, 6, 21.87, 1]
  - [95, 10, 2.205465183537298, 2.8713781903742595, 0, 9517, 13, 6, 21.78, 1]
  - [96, 10, 2.193495337314025, 2.8971771830908817, 0, 9607, 10, 6, 21.79, 1]
  - [97, 10, 2.1368691893776175, 2.953762597271302, 0, 9716, 14, 6, 21.84, 1]
  - [98, 10, 2.354058526971125, 3.000276200510773, 0, 9805, 12, 6, 21.91, 1]
  - [99, 10, 2.0016313434444255, 2.7455093773309347, 0, 9906, 13, 6, 21.81, 1]
# checksum 3c63bc96b40b998d
