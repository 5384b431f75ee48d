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

rng: 3135188699975392633 8081390300264320363 4712717584947465380 12134473047841461395 9250531957639109547 1672249677603910775 10342862403433519589 24067872216760110 17738168263278603899 11227149343988826204 18132497438312708930 11985516215155891365 9059596970572038298 5890894987902242441 9879685010795739888 8981270214402861976 8145073831691687570 6490629874449106636 16436708047103289833 9265765975665438846 10772062765398646355 11685038486491105131 1264246394387945646 12133952657048440407 14780813187120206018 6717852120565310986 1136174926741340468 7250177998340493685 7235157437168499788 12423124885001648352 14608144101324227928 13213158412395645072 18198336546501767369 1013353008573927773 1873993189350438869 17252343134630903933 10824333318050605723 17830681083317362664 15564061599331481925 15581649336631899556 3283745272387053976 14974226747261021126 7780196802822396419 16393834535405284346 13096701298317506560 947844822045081121 9067123579019055104 15738976252741256284 9931744893082974073 13474969183142124767 13638393029208161931 9383848007665594566 3683038249583438532 10481406205646479609 15078121667515686213 14078873988589132406 14461041083748833458 14554899304447149738 7241226668453281851 1454539354425951899 13337006904332917859 11972915902242909417 5825631527765028599 3209990408987446798 4177352252732303528 16924844953044017044 8193496953661811510 7782709335491867961 11423598247659612292 9642222408131761889 11344219249533417749 8511494953241102136 13244852429177978076 14289773683505030201 18063616364195306699 9394903672623818209 14189431626533814277 2735528321042979077 7925231560386942681 10861491712566346582 16667486351488799383 6204511407073647553 8597263663725845424 11884962604824544898 8020627285555759420 4548141990919309325 3806076210751552379 14027891665382392230 7558980155008585076 3931680851447718830 11005013965513205911 11887353737424372953 9013741867644579278 9817550664269957868 3964582268547923173 15428442275477946267 6477495610708619196 11614915701069058407 10733263329956273029 1053006968063819825 4763903546108884675 14055729563582285118 15221349629737060457 6135147816512364207 13027541877711131526 11938866719812017173 8244030131187202991 17548984208691440996 13861038088320324743 925605640773361745 11017915089463173436 5643543415166063435 6972743604780316572 2662034216484390504 5159441823398905653 912299756568063241 349050152242915534 2443216491924781974 7472333862906200165 2043219956037285025 17198760817885990907 10599724450972614318 9488996878621577326 10792169415071176818 13373366155660640345 932117886492300615 653970040087004638 6023707628275516778 14096124403994372509 15090026994490205547 2914732842370844178 8288887439553682751 11840190374677247973 13128227844361715590 4866009022065993498 7505467013434944826 13376902311588194439 7213941008227948515 5254580185674110906 13487953149457543439 17174507451644861346 2574422332961268140 13085364770957997821 5463161349513096167 6935298860770384097 10725744998838239919 1990887805572570935 6683685756092032256 1348041165210452291 7387580218282711465 514901598985713755 1934540007829204456 4670969463199933880 16896780134896189039 3085241623465826780 3791270076693734498 3512075230245969309 7991748844680897191 4429172753440404328 10042085116457505977 785020182634635603 3268750799603856667 16471526696475839223 5778209450378018660 5940259355166627333 8719677106303847387 10788867817037921678 11876960962305077920 14413650549933915823 15422583567617922117 1866720779358401072 16165405970986029420 13616250803572740200 13141747776827019189 14197302700955658640 431313835779890781 4025797433445468735 3311182097708697055 7364724237030475854 11147216363593736727 5188583099295419903 4761193162551364940 12047387903712183123 4422411928541563156 6820155032820602712 8914946688079288099 8873248954149179256 6023805150355496726 6071508755157529292 7231802257294136835 11981684130766956143 16769907557247438699 13067920608462523385 8409590420222905449 17025956450298283724 4043465009193153951 1705632985967798521 6861808826912749769 17252322132706519483 17995425322372149183 12532202850871599088 10384443676457023368 3224574510709882038 15755121817794497089 9908546677086690140 1027705331466320948 4342197789779386319 11355794966853712351 16696858876105607225 14041061767929906379 4264070427295758953 17974862964814256680 17060400924151746254 6104518739715619808 17820395022802498510 6466916118456139214 13587722224257314694 14545081290643453840 16805806855618072915 11559315816698301080 5915574628331040933 15030719775723057750 4608548020273031915 2112969592970223562 1956619693576168090 5681265189152560874 6319984515942378623 4306963210209068526 9871097932779942237 16351646785183089704 14411607355918892361 5783871961956761121 12374910450908248301 18259549123234819671 17026100167738776281 7728352607050913132 8469188033772013114 5020030021465210791 3049577343434486143 250741284310948763 17779055360072436081 7890494392716697148 13179190705193494519 1560421080819371770 13149178557329856284 10657505942153091405 4481789817638028813 18173002339739281644 5295391699483954174 11105376130780458658 6544467183745910861 3621667475515443988 5197351163689008808 14280297686068474481 14050154762983865112 1504973365863110048 3734055797313803393 5538557370224174227 5208617316381407358 12439958232462503976 16223920371899327096 16699735012101118437 14201854189390400507 1141484987767702511 10407740764013480899 10529265691132695627 3717591769736248273 5639918301923716853 11955844358716723355 15902601326996902045 4619035070072191430 15659604687024495041 18236598903021559164 6597210548779840636 4508255683785135926 10421690993366395353 10232935104410404493 16031640409578115752 2259865912592271156 11830629882103499385 14500894537509927290 5833121745070927441 6347964900218940830 4448906030008922633 12607169699567729514 286663323529943416 14611107936738162880 5446859004818569595 17342814053158446952 17040458500823529921 12213731621260832378 18011943491417029099 12708304008348686320 17872960006856408468 7795781290818853781 14069204431980567790 11061482856120803585 7370744755885816884 3344224685228357243 11675993316468104902 1201627308487036742 9546391653696476027 4851077904851894253 6713508515689885197 4150586845619068489 7770124772517223254 12798105983145844751 15775315686147109966 3789908150721619115 17550365087995129229 14452867414976615700 11342092914587005751 237
next_genome_id: 10100
next_species_id: 110
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 12, 26], [9, 6, 21], [10, 8, 23], [11, 7, 25], [12, 6, 27], [13, 8, 29], [14, 7, 31]]
  splits: [[0, 8, 13], [1, 7, 14], [1, 8, 10], [3, 6, 9], [3, 7, 11], [4, 6, 12]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25328198666016843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2566410664464427, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1556916147621219, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4415052303384966, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.408713354767641, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2904404406746237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7735749848578295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3501532034780379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6755050331432711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9433520737632288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8779125554317613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24927249528121037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4646729173417409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6229397754861208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8475014014139547, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1021142384031544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9433520737632288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8779125554317613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22374917365890257, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2518511066926683, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4054344528361724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1090296526375427, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7828117732343877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5668257481799998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.580069705581871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.02363111947682056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11500421090089186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3146657771763072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12171959002545929, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8078786290683819, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4115701653608148, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1076219635430138, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9663613167120584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1135447385677313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3542884933952921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6544601793527616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9970122945210493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43870293130843624, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4590796852743284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.728371296831943, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34940630138823936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7589554136546006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1747840227751223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3542884933952921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1517823041154982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8652289631691382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18466304585880094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6651894556939308, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20633835919732946, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3501532034780379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3506852596666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35085818843982475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4100956642624059, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9890191133160062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.271832244094191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7906489746366823, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8044994117438804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4628926459764502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026855690709506552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6409543715728542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05826919923336238, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.002199441214493475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.394498408890671, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9428280612043369, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0959674597720244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2430164735128684, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5926867124441426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.621177413016681, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4839215079302313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3501532034780379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9598428478496175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.471410308822425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8779125554317613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5031401068794044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.825369722897735, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8393039255278792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9222917064437395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4337168411672847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.218354862665313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5388257579956773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.09420098449852, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18990537281308373, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2536150573575917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8066771804620287, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.598490785590361, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.271832244094191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3008263217856435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32350501698192485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4444302247211048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8044994117438804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4030269383967215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.015004327769551185, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6409543715728542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.002291917701095565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6698099772908648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2102711948581441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8404764785201995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2430164735128684, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5239586477266875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4275177542714297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1988536953297135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.697513765104459, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4123607784195731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1170716665654674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5816445989195477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4838627217191729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0509281703521645, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3501532034780379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3893662474084495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7725732064106292, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9433520737632288, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3174878475207803, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06469904688679262, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9285732258083241, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8718565774450804, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6648220690254512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2602028711563493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6426412851611742, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7389116142131459, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5559559555434708, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.430913246439464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.354506860594239, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8464831550143768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5851307787735804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9222917064437395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07763295567130549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4337168411672847, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.218354862665313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3633927103491501, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6196543183926346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9526409413105281, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5677722259848951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10305851033996849, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0527975559274845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16755725257452236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39331430155369784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5247701669567644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1217881145837747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9645370106147286, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05639596625776666, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5143776969597346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22232525151752885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.47692142761730394, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1684472320742536, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8165628426526388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7188091663011066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09681422243475515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3625324329392543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3717618096417056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4517663974534216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0465114910924824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08741935489033059, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7291848399166851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34900539822738574, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8137705665683463, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.5805099133132194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.75512365071615, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.710454710521131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9638992425953945, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8097362139029656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7010217292879791, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32136123797550975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8717768490642683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.326451541657005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16939656585740331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2959066801451624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2762462740540035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.0342976783437836, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7373016032539983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9431938813730776, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2793300894637576, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0037815119812556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3373962950741705, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8116625486641518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5917483825847212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16939656585740331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.13631180900718942, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09681422243475515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.014102223513409284, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19650118587357057, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.044903231671442834, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41952542821342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9734693449226646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4798120573420037, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5405346568799726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5546593897080014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8616552727351876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7080351782308567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0653532057780868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.257642165323573, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69931009853244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.43868985734357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.862649188991557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7162223848726246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1907818993956463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5671082391564107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.408716031980632, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.898899117559216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5875388543466912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20987614667834664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2701181691417047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6921143952066857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6321031213875643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4517663974534216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10887873018616201, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6612568155551832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17550914781194776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.40336623743534195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09681422243475515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5977540747421435, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9192123643015004, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4517663974534216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3117240870576439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6332121638658168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9430913190248255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0941142342849022, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3758227523348219, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.229000026031626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6766123497954752, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0677503242511714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4517663974534216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0696091477833807, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5996470295277117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9804727054214926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16939656585740331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4458887578626266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09681422243475515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6091635696754523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9158236849878423, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9610310800134896, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3531545129801374, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6215842068841981, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7051037501626485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2183175965580582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4552922946967684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39741726368535013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9804727054214926, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690758313364186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17283501512577748, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4053836815013565, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0043690577249478, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6015672650230517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4415213620513248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6033643753203008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8888667391354691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28892873232865524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48005488801998447, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8478141818011098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16939656585740331, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.973991085270807, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0879552360000313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18952013305846327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.781600317239886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32399823312084985, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39741726368535013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0666107071737492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6194746204564293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.337436081844748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5354329791750645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1363454783610114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.697603990640997, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.242074631944627, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5967649586766031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.928541046658627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7433511095521176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4766888152973445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.0411077876287112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4811964422459881, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3578840025030425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7318688508782677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5635031460007236, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5842734388352557, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.887278006474348, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0318746393194034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8897854483939154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7294499870030924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39741726368535013, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3459719798522439, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0666107071737492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7046567120635278, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6194746204564293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.690933439486309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9727433757643825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13025942383839206, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7138915769564409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.069809912686531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.697603990640997, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.535222422861454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6400018284212308, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4212302918660582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3483600016711922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8041591562453867, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7740243317237849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.27463262454457094, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.505536413514001, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8235146641315828, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29201502308298455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4821406460488418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8427621902425042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1783414901025191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5292222928884238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8048529576457394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9125060165259811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9384387911409231, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6072777228848907, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.694009510767632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9949212516597963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0349256038070398, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44153968016260337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48392032200246815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4186585676981268, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.167622331259397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9241733091741047, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1419010599217048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2291714729435292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9631579223392435, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5845627530383932, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9637612448397306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0646702686148947, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29201502308298455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.558657356554996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.239564659153801, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7632753518912764, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9598035617380843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4640567264130957, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7857239359555506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23022958849235542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1587283332217364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41265534273037013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19277149773509525, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1910239788219528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.983572448017165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8576130243221491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7798785598008853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.163619263205406, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45372555595893227, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -5.245651168561474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5355161282302414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9950014775928442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1530172626533588, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8463986781597321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5279788090814551, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5113813457621359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2715941990320537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2616250747233345, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4485802716089398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.55724262804669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4521026067929497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0690175189093907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27796564675926705, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8576090096574269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5113813457621359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7708897558768484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2646008182104741, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0232800319682425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8285307561292248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1568624815345131, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9834645489538599, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6019264410165013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6194035007532731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0192039295479036, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3483600016711922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9474518070923234, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0359358614164222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.928787606664764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3209349926488215, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1275690420143034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7539457899325726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2501606688678573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.613604125249246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.541068544987898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4466143003222441, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1511875073041167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6245650928909292, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06542856869451075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0823287069145915, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8092415218807406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6190133205896126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5856196750697662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34966518934234414, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29201502308298455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4821406460488418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.558657356554996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8021461021145686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0018906866575602588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8744567229617115, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9661905304489387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5851461454296643, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8048529576457394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25740169193989415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1587283332217364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41265534273037013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6072777228848907, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3186763728463581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25854118786545743, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16083241597956055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8025621246507304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1161053257048341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6662159786292512, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0016680100213122, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1161053257048341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5621276422026833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10283663152164618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0185806133883677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7857239359555506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4312444664886044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0359358614164222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9874955348566508, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8489956380539705, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33508242116654363, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5706530267029658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4821406460488418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.373457121735736, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.486686990194994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44432188933488714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.09621365003072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.671595543560617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8048529576457394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1587283332217364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3790960518833314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12612210505338978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6072777228848907, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8325142339196601, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.998210407510613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.55724262804669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0690175189093907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13944781262357708, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4147553478269979, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5113813457621359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.15901506208521865, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6806467144846793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4056401440364494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8201904271341072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.616119664786676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3877003330537585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.417438946960607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4342740581164899, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.673334338384972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5200468090703168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3483600016711922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2950155168067314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3498377472778117, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46250707385434464, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.058986365101421, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.363216623874122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8647136926356037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6612146175711343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43385977356285343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1161053257048341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8534300466525505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7421114489388576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35944859211693003, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6194035007532731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4942768123607912, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3483600016711922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7803566348197865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1161053257048341, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.414058803627696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0359358614164222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.332776292419939, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29201502308298455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4821406460488418, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.748542418732986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6194035007532731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8962517431797323, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33948936738464564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.7424138010958066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7708961111063963, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6170511368545765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1860538211619893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41265534273037013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.878437779059025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3816613543860288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8919483013991715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.55724262804669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3234112791087247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0690175189093907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.768228636139745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3722072459380683, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2300459722690225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0740337127526725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.7555786205910984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8735104439833971, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.919640419042092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2063369272691541, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7803566348197865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7976898701717294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7824644655494283, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2464658243904354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0359358614164222, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7183783278075876, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2750440439870254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8600967983664652, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4106729781805734, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.767262966862564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.329366578098164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0588942502161938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33052945021326685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9224125125134088, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7418311205586776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6393863803060182, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8048529576457394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13372050818266057, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1587283332217364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41265534273037013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8342017800241062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6072777228848907, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.483670658478802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4555244176138732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8622112267588244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.998210407510613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.55724262804669, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0690175189093907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0776833574054052, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9358822474524595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9363005400310951, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5851787813263098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.427112271234987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10087190223480125, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5708073460375522, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.846138076928073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5020407692187906, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.3631898158031286, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2999270184151004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1080499214335866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.535792940737148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0978913302421813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4383439715029511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.44954227894747756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2430168995508326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6526114765910302, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4633651132867274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0021041125817169437, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 1.3617894939122686, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.27254369494046593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7338623812505443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38974120322137373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34470296796885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6401458678064292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.069714015778842, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10247439559150448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8167718534676227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.7026029002499434, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2382590893921162, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0525341741378142, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1863961984123117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8437610602531045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5838298035801565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8111564820486793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8132753174219858, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6333907552616425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1034666227428345, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.04307432706334524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5353008271377018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 2.3626505759816383, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7903674289639572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6267994069996807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23292929715033375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.610124276831459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.33810816928587384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0756077886467152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23991125271662966, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.3082215988368031, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46198419452296857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3689547409782024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5934106124584146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3334586746580163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23393811149285493, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14071841775313987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34470296796885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6401458678064292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.981882679128588, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8167718534676227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5171073290569317, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08535261210119915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22284719546014697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.1161121190678867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.095867110265303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7217929587839069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9380447880722247, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8060475133131455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.052497596882048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1916388185213744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5799512203853368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9447231987553769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.203157126421991, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7599931735426795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17007694619267594, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: -0.41179164601141977, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8748468408330062, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.890239310580948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6988476961694966, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.3599288435284418, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7970212195837042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1291583471971555, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.9387409239949084, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.145581377936002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.026752090218847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48475953188577914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1153474926206153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1075189690754677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17667117523680975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 1.7707712739972203, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.839257611271949, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.145581377936002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.026752090218847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07556232179048306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.073724804934582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7376453655664098, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2617574518008403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3957189397275056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32941799349403844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29472946368135866, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0806771305305416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06563612595242885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7661479139977998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.63021510974417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06733017577034041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2436763794166033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34470296796885, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0722940373839638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.922379009319796, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 2.4550299466827914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9329286144473884, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5353008271377018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9167194299586838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3234909511753323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18223136529530382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4293560314505027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 0.40334211321772817, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6481494986103904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12863608819072964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5353008271377018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.0920255057120274, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4097932290151356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9532360189881611, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38974120322137373, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03282645975241438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.124036885262512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9768356689899231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.11148848158082869, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5353008271377018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 1.4670625590312139, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5496406448165977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6569740521182025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7872971575609493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.165850281268449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7206239548600559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7162230446003868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.235719956992931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0062262152654067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4308537533739566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: -0.12658559918044998, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
      - {id: 11, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4525018312809208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7870674332917573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1126658668911942, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.080659918404352, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7974174755988356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6101902981450025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05848121439474063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026544057178160385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32315847743837817, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.32616561443397835, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07341336578056512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8070008477389359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
      - {innovation: 14, source: 4, target: 7, weight: 1.6254370162714082, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6179354177706338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.617047611702578, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2957946896036094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.32941799349403844, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25633548615499097, enabled: true}
      - {innovation: 24, source: 3, target: 11, weight: 0.9706067473344006, enabled: true}
      - {innovation: 25, source: 11, target: 7, weight: 1.6714360555506909, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2237308301598775, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9076407004752187, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28444772497760834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6609253715352175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13298790764853008, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5395947353939705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6912004994659404, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3951035898515336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5951306551451929, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7043087622792652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8154964385901203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6540328320681201, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13937051448476875, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9647555922134405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9797560973648856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.964230977301976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.361552119364802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0432904487807542, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44626122987102756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6341472191288131, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3015518130569831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7375019805367715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9850605886243757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.039366469708187, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.25877173371832, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2305644050384764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3963401961289579, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.12647121214130225, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5687577085116926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0461232808108136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.107126938046641, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -3.5892654114733746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6003481435571012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09051886748397253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0693456926522618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7901725648182287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3254413979278827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1758475754657242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.95558089334383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29742074670403384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5665432201411233, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12916015773273334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.552592428527911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14788339776199194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2889171126491232, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2545052934650232, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1292641643587672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5882589416725896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5070132914109573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1944101530802258, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4938045035052659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.35858468819868783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3105381919317656, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22238926861263686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.30334865004048117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7903503540265377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5480997911707344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6854066857385419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6712225426890083, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1435314876937568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0196805125493287, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7750139548855981, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.662445322152478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.759182345879994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8919439162292457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8405171000427815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.154232343781138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.25110006959487974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10910877664201846, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44627100658218966, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.553390158639496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.69785267129432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17485479342397758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6874870903595913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03795848584412931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.689992426594588, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.27795789828479295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.866535842997092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5427932390984956, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8557344427611944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7659443532239916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6114954823212456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47131749743826407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6645663526738483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.502321823226857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46813822419790224, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4081964913774885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.2705458985919322, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7723118797127657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3621631520852141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5974296732651697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.148090985959362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4299593489384748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.0929222575771727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9261398380375034, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23405995961471898, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3695347704801153, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5034534404455672, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7847765997199265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07871822554823285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.39965216582423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.661225391560202, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3542054903108056, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029048747912594708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6666556765548624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09880700570157502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6937535903020342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10753189118942005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9461083418722427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4769056799276348, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.018381605389995642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.019633557583143668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8990011181017886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7562767190291313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4328679291769224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3091344871476368, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.027564598295888254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9826847918169184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.094323679500789, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9930128469063628, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1554149283355114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7087646730598461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5819117650367426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.633054607851299, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3621113101062354, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6690799835073303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6346205984722799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40581613136276184, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8798167513184787, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.317025362724308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3477534200861814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8174020508870368, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6914250355153426, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17306461473625195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20674094579250135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6003347007604636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1694456438625944, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6536973338951633, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9497612617953335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9798899496529943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.198944037583605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20868510323909603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.770413308973143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6103204137376395, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.174016222542041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.004264868870258565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9766865446587926, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9497898969202263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.198944037583605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7553324536579629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07192677748208087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0309745656623355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.23544208341094475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9497898969202263, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3607628286652872, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8528367782678044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.33926617354261324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.760519810724788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15023713591174132, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0866054952692714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1515778583637264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29258601388550753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4919501203737432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43636334313304004, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.615805568408221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09148958136223084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8135601181096216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15178975830806485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.546505112045584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
species:
  - id: 40
    best_fitness: 10
    last_improved: 59
    created: 41
    members: [10005, 10009, 10012, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096]
    representative:
      id: 9987
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.859748966408866, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.15687033066455247, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1757493405032995, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.21512678385858486, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5623286448830738, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9404933439295194, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8066383330888506, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6683860507911611, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6501586821779204, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.08764871906365679, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.26404413765797224, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.14640369926078511, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.03814155684499965, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.1637966987658688, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5286688636068709, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.47488400029067696, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.2697069181950106, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5445679094712315, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0310248265760187, enabled: true}
  - id: 84
    best_fitness: 9.598939322597463
    last_improved: 93
    created: 81
    members: [10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032]
    representative:
      id: 9921
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.166277254138079, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.4343494758539128, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0305337460712347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.36471633782037904, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.23348839623939555, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1810007893737888, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.076078274513152, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8999581501885106, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.711592860073426, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7056649574666265, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3391746598331398, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5737637496968448, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6802622319426218, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2789694635250592, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.87955881011233, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8240063764099924, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.24561440199327478, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9389741811403935, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.4871096679109974, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9995628951345086, enabled: true}
  - id: 89
    best_fitness: 10
    last_improved: 85
    created: 84
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10097, 10098, 10099]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.5214050109583237, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8555699119125173, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.0056736830260466, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4900796566834613, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.304430684092973, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.37157604737499206, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8271102849602701, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5393146703290501, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.022088963580291, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3214997028782628, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.816712268920603, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.6667002744031778, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.07114514227845, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.9083668700567364, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.27403202890695244, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3952834290341909, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.42850392784720315, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1134850616463951, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.20689066577898696, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.1974070651879786, enabled: true}
  - id: 96
    best_fitness: 10
    last_improved: 91
    created: 91
    members: [10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076]
    representative:
      id: 9957
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
        - {id: 11, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8153405083759713, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8558559016261716, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0545606053204986, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.6255723305519767, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.61251523796356, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0881854085504423, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.7763538848480052, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.08592481246461253, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7163903975746523, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.38974120322137373, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.03200712211449615, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.34470296796885, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6401458678064292, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8679101015476318, enabled: false}
        - {innovation: 14, source: 4, target: 7, weight: 1.4043356948607597, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0631339012401444, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.981882679128588, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11030252333112897, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8167718534676227, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.005306244312288488, enabled: true}
        - {innovation: 24, source: 3, target: 11, weight: 0.9095225744166894, enabled: true}
        - {innovation: 25, source: 11, target: 7, weight: 0.8148274201217678, enabled: true}
  - id: 109
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10000, 10001, 10002, 10003, 10004, 10006, 10007, 10008, 10010, 10011, 10013, 10014, 10015, 10016]
    representative:
      id: 10000
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7129149712599253, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.281769997033651, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1834924414350514, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.47955176666485333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.18270054536195346, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.36073413505283614, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.2630989365557068, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8334108643912497, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8484239061955606, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6020609734611686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7071437798670135, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7799944894128635, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7468590085978727, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.3113754124608293, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5973747364425877, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7127140017178762, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16764148469088092, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.114617724055104, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.004521187654963121, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.5223187715614133, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 318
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28516154788738746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.106175422640588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.82844818724482, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08411175106493196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4977549522374487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5007952679147507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03312630143007844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27844692489196565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05125130087709895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8341531290379061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07954774095780515, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.744707603533058, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1774208635439575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.052774100470528884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14144986007808158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.527992999290156, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3776446251610376, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9922700335961634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4787917834955983, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6384009441183982, enabled: true}
history:
  - [0, 1.004687239705727, 0.019776729133075977, 0.13520580681514438, 0, 1, 3, 6, 20, 0]
  - [1, 6.30239669948938, 0.12808439895907353, 0.7156836614686554, 0, 118, 5, 6, 20, 0]
  - [2, 6.30239669948938, 0.14619637860738866, 0.7671810533852396, 0, 200, 6, 6, 20, 0]
  - [3, 10, 0.6209818732526753, 1.7408181464848373, 0, 318, 3, 6, 20, 0]
  - [4, 10, 1.1194555861229338, 1.8945320222603765, 0, 400, 2, 6, 20, 0]
  - [5, 10, 1.1468955017330984, 1.9352953996117002, 0, 500, 3, 6, 20, 0]
  - [6, 10, 1.5927189565719977, 2.6773560223151542, 0, 600, 3, 6, 20, 0]
  - [7, 10, 1.2147984576901398, 2.3875200075049143, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.987898801170589, 2.0313113639069185, 0, 830, 5, 6, 20, 0]
  - [9, 10, 1.0023075159075787, 1.6999992090231537, 0, 900, 5, 6, 20, 0]
  - [10, 10, 1.1424280294292428, 1.8612625632137245, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.875537965184261, 1.7172954749769342, 0, 1100, 4, 6, 20, 0]
  - [12, 10, 1.0277215016099763, 2.1169694295853554, 0, 1200, 5, 6, 20, 0]
  - [13, 10, 1.9109295897261338, 3.0075372297898424, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 2.1516232921779017, 3.057972689122434, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.7562604428554318, 3.006058429242574, 0, 1511, 6, 6, 20, 0]
  - [16, 10, 1.7485700937202564, 3.0056867136133616, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 2.078060791149213, 3.0336272266720887, 0, 1700, 5, 6, 20, 0]
  - [18, 10, 2.079822321562628, 3.2299446887698307, 0, 1800, 4, 6, 20, 0]
  - [19, 10, 2.2901130795554505, 3.1222586088724733, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 2.4649345362886224, 3.1367558063079692, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 2.447813535423282, 2.9985148788605085, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 2.2963291241057746, 3.1720005837875753, 0, 2200, 7, 6, 20, 0]
  - [23, 10, 1.8986739891505235, 3.0176525130973197, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 2.0486673907221107, 3.2066136568096577, 0, 2400, 6, 6, 20, 0]
  - [25, 10, 2.251433059272709, 3.2725506600431364, 0, 2500, 7, 6, 20, 0]
  - [26, 10, 1.9198657093530058, 2.883567358846312, 0, 2600, 8, 6, 20, 0]
  - [27, 10, 2.5272041938045966, 3.2737234544726936, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.1054341175072824, 3.122177294979757, 0, 2800, 9, 6, 20, 0]
  - [29, 10, 2.254729633460542, 3.190671314792978, 0, 2900, 9, 6, 20, 0]
  - [30, 10, 2.978332113059983, 3.276921586225517, 0, 3000, 5, 6, 20, 0]
  - [31, 10, 1.9900621275563817, 2.9054758849647824, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 1.913579367790138, 2.963906883498191, 0, 3200, 6, 6, 20, 0]
  - [33, 10, 2.297874994094639, 3.0736092629138185, 0, 3300, 6, 6, 20, 0]
  - [34, 10, 2.371357030292496, 3.334064036615125, 0, 3400, 6, 6, 20, 0]
  - [35, 10, 1.8728717137603408, 2.8185250008248506, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 2.185310508924478, 2.988055760024488, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 2.32112635218402, 3.0888101756451802, 0, 3700, 5, 6, 20, 0]
  - [38, 10, 2.1058784893513187, 3.0759879506250036, 0, 3800, 6, 6, 20, 0]
  - [39, 10, 2.2181779228191654, 2.9934145290646845, 0, 3900, 7, 6, 20, 0]
  - [40, 10, 2.621467837314331, 3.3269484064592807, 0, 4000, 10, 6, 20, 0]
  - [41, 10, 1.9667093741957316, 2.875481309422544, 0, 4100, 9, 6, 20, 0]
  - [42, 10, 2.194435393321297, 2.9266333910797533, 0, 4200, 8, 6, 20, 0]
  - [43, 10, 2.226570923601734, 2.93824523554904, 0, 4300, 9, 6, 20, 0]
  - [44, 10, 2.544125112377939, 3.2221994966606715, 0, 4400, 12, 6, 20, 0]
  - [45, 10, 2.3391680120229457, 3.1638492336192385, 0, 4500, 10, 6, 20, 0]
  - [46, 10, 2.2015126132025733, 3.046559407746345, 0, 4600, 9, 6, 20, 0]
  - [47, 10, 2.592086871677499, 2.9298738571300755, 0, 4700, 7, 6, 20, 0]
  - [48, 10, 2.6248548339265825, 3.124473854491643, 0, 4800, 5, 6, 20, 0]
  - [49, 10, 2.313555894721855, 3.035094013777957, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 2.2915755687598756, 3.135839462547755, 0, 5000, 5, 6, 20, 0]
  - [51, 10, 1.9142923162367964, 2.82884716151803, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 2.0097538827812884, 2.8058584806032654, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.971288552201458, 2.8196569241353653, 0, 5300, 7, 6, 20.01, 0.01]
  - [54, 10, 2.206305407610442, 2.8124403305718406, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.6008128241999584, 2.4368941746562025, 0, 5500, 6, 6, 20, 0]
  - [56, 10, 2.0410872681246857, 2.4908800655715178, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.5984126250892998, 2.4254614312255396, 0, 5700, 10, 6, 20, 0]
  - [58, 10, 1.7818043617104957, 2.7320212528077406, 0, 5800, 11, 6, 20, 0]
  - [59, 10, 2.0852772165377083, 2.993665399667484, 0, 5900, 8, 6, 20.02, 0.02]
  - [60, 10, 1.824406778021561, 2.856418274962055, 0, 6000, 10, 6, 20.11, 0.11]
  - [61, 10, 1.9164737801895821, 2.8502185668790685, 0, 6100, 10, 6, 20.05, 0.05]
  - [62, 10, 2.5627633377695878, 3.1773537199952666, 0, 6200, 9, 6, 20.08, 0.08]
  - [63, 10, 2.3942587744507917, 3.205751158524372, 0, 6300, 9, 6, 20.11, 0.07]
  - [64, 10, 2.6649634404136036, 3.30360671185196, 0, 6400, 10, 6, 20.11, 0.09]
  - [65, 10, 2.2993420475239987, 3.042653876691101, 0, 6500, 10, 6, 20.11, 0.11]
  - [66, 10, 2.1372418752115463, 2.8756623135514916, 0, 6600, 10, 6, 20.17, 0.13]
  - [67, 10, 1.9120800863885308, 2.820317363835854, 0, 6700, 9, 6, 20.13, 0.09]
  - [68, 10, 2.507441871258206, 3.2258308790791346, 0, 6800, 9, 6, 20.12, 0.12]
  - [69, 10, 2.1816550697279773, 2.9685864706508815, 0, 6900, 8, 6, 20.15, 0.13]
  - [70, 10, 2.3276220569889623, 2.8768414587779914, 0, 7000, 10, 6, 20.18, 0.14]
  - [71, 10, 2.1836165355773574, 2.9286263550029235, 0, 7100, 8, 6, 20.19, 0.16]
  - [72, 10, 2.0769019628402217, 3.192109270424782, 0, 7200, 9, 6, 20.09, 0.09]
  - [73, 10, 2.7680355442845386, 3.339681515242592, 0, 7300, 9, 6, 20.13, 0.11]
  - [74, 10, 2.693235514625978, 3.1658687677818134, 0, 7400, 8, 6, 20.19, 0.15]
  - [75, 10, 2.286411766049751, 2.9482733304259776, 0, 7500, 9, 6, 20.14, 0.13]
  - [76, 10, 1.9527376614160241, 3.213173939045979, 0, 7600, 9, 6, 20.15, 0.12]
  - [77, 10, 2.498938448909455, 3.076699401048758, 0, 7700, 6, 6, 20.27, 0.24]
  - [78, 10, 1.9784908538034045, 2.919593520368954, 0, 7800, 5, 6, 20.3, 0.26]
  - [79, 10, 2.2410511484235585, 3.1093506348395925, 0, 7900, 5, 6, 20.28, 0.2]
  - [80, 10, 2.102532637705562, 2.804657218333264, 0, 8000, 7, 6, 20.2, 0.14]
  - [81, 10, 2.368747270570067, 3.256323363698778, 0, 8100, 9, 6, 20.23, 0.2]
  - [82, 10, 2.142145707113105, 2.860270971085802, 0, 8200, 9, 6, 20.21, 0.19]
  - [83, 10, 1.7625005114447814, 2.7105984396935217, 0, 8300, 9, 6, 20.18, 0.14]
  - [84, 10, 2.215923232910476, 2.7881256294407177, 0, 8400, 8, 6, 20.18, 0.16]
  - [85, 10, 1.8670827865845365, 2.6900038747814423, 0, 8500, 9, 6, 20.35, 0.31]
  - [86, 10, 1.9915101737331937, 2.8244254841807215, 0, 8600, 6, 6, 20.27, 0.22]
  - [87, 10, 1.9154460024684485, 2.6929025946781273, 0, 8700, 6, 6, 20.38, 0.28]
  - [88, 10, 1.9039130359942258, 2.7675916428449097, 0, 8800, 6, 6, 20.22, 0.19]
  - [89, 10, 1.6544362826664558, 2.553646349163899, 0, 8900, 7, 6, 20.6, 0.55]
  - [90, 10, 1.9580706702766775, 2.6831496611621386, 0, 9000, 5, 6, 20.3, 0.29]
  - [91, 10, 2.287202930118891, 3.071634200871598, 0, 9100, 8, 6, 20.17, 0.15]
  - [92, 10, 2.631026174123895, 2.9846975782665393, 0, 9200, 10, 6, 20.37, 0.37]
  - [93, 10, 2.2322260559469593, 3.109524280208705, 0, 9300, 7, 6, 20.3, 0.28]
  - [94, 10, 1.8120630661958241, 2.827724174769896, 0, 9400, 6, 6, 20.18, 0.17]
  - [95, 10, 1.8539902589389388, 2.7507978534109347, 0, 9500, 6, 6, 20.38, 0.33]
  - [96, 10, 1.847982883540825, 2.7822683681829816, 0, 9600, 9, 6, 20.29, 0.24]
  - [97, 10, 2.791841805940787, 3.281875893581707, 0, 9700, 7, 6, 20.12, 0.11]
  - [98, 10, 2.1796043637362295, 3.059056793697293, 0, 9800, 7, 6, 20.2, 0.17]
  - [99, 10, 2.315920657747317, 3.09134342117184, 0, 9900, 6, 6, 20.31, 0.25]
# checksum fnv1a64 cdc4ac411deb3e91
