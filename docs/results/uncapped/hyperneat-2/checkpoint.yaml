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

rng: 14065166045887714225 10802536794608678119 1833726867490430192 4067103315384284678 16830340404103361408 15222549417616402262 6892329914940286023 5641821540624890283 5797656417548896227 1335164685387527657 15920635040266924569 16503854152433065124 16488512925197452487 16987043923009421673 15456054001233423611 11215908246280714824 9440752918207911591 9320505685510455571 1176900333793703565 18241357164448928427 7349501273718083774 976148449234347251 16025756029658013371 4948438532219823183 13195242831736760409 13096229532091374551 16077393412503522124 5635455491686639008 9288386682563836854 13550892382727808125 14267033417325589457 17221635138470066336 8244480089890490452 9011659992858443677 2529179890374969498 13570533576857359946 13199148227580446490 1175423370632291632 9630693765030069469 1139136668496412780 3391412775920939488 7169790635906472589 16842865328744153956 574535005744301481 14269730481042968480 11600696889844384712 6866421586584743755 3442693674836804074 1195055590322148239 14956890930517365061 4780869628161758765 4714137044239022980 6243081638078224495 14138211291466866701 13255835641161624107 11167308746333151627 5317369257171372609 3449309350834696497 558362485794339753 11282520400541275269 11099854007036673814 3066292192857207183 8602793504142010957 52945784732781658 18397771496252501676 8052048849039664854 3168041744519061126 396789319699445789 649418555768622891 6903053966334595925 12279108522053073410 16134768329610184500 14652004472983334271 16159071972233887166 9300888629651376485 13010181132444862548 9219114447243223734 7159535931248663697 4969230291026476893 12393624618780850101 16315980499295950725 18152149153121370598 6118804448129322195 17283060704890029383 10488977243675999611 16680245285619636011 17882487934722477483 14103546601756995341 10698326936990122011 113496818345101732 9174511560598476968 12904037171987424430 1331417937471080059 313235532464792190 17326037598025160018 14008242566515991435 11997793423707911981 11811058100487511398 1781142356387312567 5239791953687175066 2426025090714487328 2187042223194500798 14338084105062214405 17245594732004298677 5163209926856037726 11343534910580283003 6282795039929272542 7421095655916436943 8616479263753668788 3812358856186562695 15521612598587388998 10244884998626070816 12965286033835322247 15522635804315220107 7850526604582304615 12096653687229563772 17745275877985722086 1841151072099350192 17371718344674429465 2748016423840821363 15808052064326324356 1632439968430742286 1912491377809702685 10370428462950850137 10452559519031694168 17397007562463706948 13261450935718761105 3871826349616614210 12369196921614385664 14838234820438995841 9409670830190253630 14476987303289627009 15397850757845045503 15355013331911259556 17634950705576116940 12302735880808191165 13885800838793215943 8187138180851834885 10395001708702016823 11349463828545052581 11211336181595281913 10918542325403689724 5366524765048839900 15339333346333287390 5819103160931357151 17393766479580991106 11577879731411342267 10496087680940702014 4906860804874276758 13649468294007044939 998438921281727156 13502747627800888219 3679638849926808025 695294529983070377 5797126825145822942 864060439298221790 2931090915551062421 17056463707294232179 3305446094745411194 1172353526740931940 13370634917340266139 16283177011210780477 5083874708774923926 13364198474843963487 7161023446054903265 8142678414717039589 8523457192701796503 12570199243351536142 6060022098434787432 13497653026610640806 1918384748851752540 10499942088158012463 13469021694365492913 6170373888861197994 9058952979183883847 12946191906310036288 16738278279382015503 9094394800214696339 12380421273316856128 2569728235925448813 7904865468197055712 1357495572555314142 14098854544601204361 17645854278833838530 1827569852631882347 13770473600344564920 2905460973960990846 7176380800137588340 7521020435537387682 14835026772475244902 18129227221810231067 4916038685708202385 15503646836714591870 6078865193005239719 1491103313022789411 8527394691416531965 3470314501923672275 5396965176590860664 15174394829801329923 9148918481168589001 11998139553551161178 18012651708932589659 7533279724706995084 6645893213541556057 3372939344928577994 8370264770308053225 2415122839081062128 14946726481796264911 5602316757842517495 14392206940308019942 3544708686785411462 15583807759545637756 1659895170124795852 13395929295424564444 10500246269228486438 3098159188713151481 13450697235752032879 17805731303328695141 5065208988238863844 2650858004655712828 11640624300615188817 9169865509975972612 6766498629918588268 3229591878089135521 8034785000185345840 16044914874616707499 11166434930100390019 14212748752481475987 4254962732998556084 3271651403209809079 17758858778961027316 11112480598578888149 13361897702136291884 12041826446345307304 6279120276231292855 10298626228490314217 16672002499853453798 3857836606669597628 3162847793274175457 3441916554669593523 9080542602747759371 7094523092054705913 2525391334798492739 10888270053922407967 3218728411358005852 8249582487694461179 15695225533042624997 11239245719815272559 11788263676859950204 17306623153898587439 16506986497764198804 5078224003674387515 9500857240913746824 16314943482245130197 6034422386723737182 15150834793997401451 16478415904842030886 10013903368471999451 9479667050050167739 6767862523115153892 16100435115123718116 15847174945179980773 6738405530279828083 3755303917839504606 8717701012991949403 18192443012960511256 13400181128060737498 9462094010183061516 13096798123014045417 18028991393559269220 12497863978555286688 2664932400160554378 12403742314214894465 17751105741638941121 13494270395525454410 9387665050518460375 11881061846488942188 314231939212294439 14931979664173555650 10095076509683340729 12174113068855461271 16691605472989779856 5594321850531251614 11897971997594296862 15235606731099472846 10818090935056108713 6844084730582460925 3476403875102954786 13653007419806399047 14272941548330990097 485901341908199695 1656587005453333106 18029852116953818115 1157285826050450846 3412425480945449976 15853884457163116836 7361518497702176874 9339819348184013872 5696905764919350939 12112613925168999050 3868162584168059568 10310835852578139586 17011988483180130594 656219952938106109 6542256564716067353 8166178207811448794 16120830815029830183 8959436268827621749 10323278109170558666 17049126259110893965 9006067677609492728 15866366353854322415 260
next_genome_id: 10100
next_species_id: 28
threshold: 6
innovations:
  next_node: 13
  next_innovation: 22
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 9, 14], [1, 12, 20], [2, 5, 2], [2, 6, 7], [2, 10, 16], [2, 11, 18], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19], [12, 6, 21]]
  splits: [[0, 5, 7], [0, 6, 8], [1, 5, 9], [1, 6, 12], [2, 5, 11], [2, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7649678008662915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4481581328235813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4639862950305886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.060617539472037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7395012823179614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7147293575682196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093413799407767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4181971816329983, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133938504809593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.481140086464531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3480974258478762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8025333550134962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29567202528919717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5595801694001112, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.49850266826869194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8310462848740489, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9303146448127015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.395179345127409, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.593461672576525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4837501386514506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.957438962077316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -5.2737860544043125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4711868229370157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2285793268576515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2819312615230942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.537539817035381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133938504809593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.551234626992287, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3480974258478762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2580587023174372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9662992925049516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9459160569123752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6600479572103803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6839046111820384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.026209144554524, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1310826988405023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.197097568829588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3821878449413565, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.593461672576525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.502267456381748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9647185052250826, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4785060682200903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27678857137411683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.537539817035381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5232681847947103, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5037007077449502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1499984473282427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.63469118870705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.429424489700749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4711868229370157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.941608454994228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3480974258478762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2161087564144961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.197097568829588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.593461672576525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.07753325653131, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.33155180851989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.6674656142988153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4538305339914497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.537539817035381, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2778445853556337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.515871619560846, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9632666829705063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4822233541983008, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7972566146385516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.684053556409149, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.911943039248688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.434321946906564, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2778445853556337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25841591604743175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9060126642520396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.459806156373983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.45591296455295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7972566146385516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1228517940810454, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9315902534796655, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.409986295031798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8185829865654195, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2778445853556337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5475604557635754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.481140086464531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.45591296455295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5280928375137974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1807895159709059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.333359286185839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5460920592555223, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0066886290924806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5475604557635754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9060126642520396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.459446971437727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.45591296455295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1807895159709059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7649678008662915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4481581328235813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4639862950305886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0680216030892575, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7395012823179614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7147293575682196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093413799407767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4181971816329983, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8025333550134962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7841816652573954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6127038824568825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.017097282702550176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30680437654120674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3078376615262388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6828578379811108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.221997299821768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.032041125409441, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8025333550134962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6287461231240509, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6943513722794692, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3078376615262388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9801153348193303, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2582603672973995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.032041125409441, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.133938504809593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07916324675884909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.481140086464531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341016160759895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.060608826811939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3480974258478762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0046238254101953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.883220634691414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5125510366439887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7024134292722515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.372583838496146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9217974860614144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9662992925049516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9459160569123752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4711868229370157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7972566146385516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8170402238809522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4512508885237249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.602796627697092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0126033161252908, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8025333550134962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29567202528919717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2407222380584613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.481140086464531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2024347378135198, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.78848429676917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0886954506668047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2778445853556337, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9060126642520396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -3.9459160569123752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6600479572103803, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7972566146385516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8170402238809522, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4512508885237249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.602796627697092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0126033161252908, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6628474753802844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6732943733576648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.362805477692871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -4.481140086464531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.022171610324433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.029322235127871, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1807895159709059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32212430488895977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.476232432404911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8353174860628233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7893467313589797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20587965035360867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1953284793719816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08774694236868585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433585524955235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5403647853551099, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13599838394583763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.373211432314868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494420807820654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2682741942530122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2850360750109595, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8353174860628233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04631285500122895, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7893467313589797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21967440796351612, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3390914184930036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5582421289236195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6689708684185405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.020285654399269, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8353174860628233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1953284793719816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8232924653203084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5582421289236195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433585524955235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4837590512653123, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31047258312345116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10966893202524014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2793326863298542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5710549625844217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7660691770498234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3203931795291581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3571328423256508, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15123970277667165, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.343094761926607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2795255549384481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7893467313589797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2733775911141134, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31047258312345116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2793326863298542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6275469657938755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7660691770498234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3203931795291581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5096693251116553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8353174860628233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0994172923251584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0735314330670747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3396329309855601, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32267377329554847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8353174860628233, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1707729681901984, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7893467313589797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31047258312345116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2793326863298542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4849163694762715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44853027853212885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3203931795291581, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.31047258312345116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9810746823785039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2793326863298542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4824476928619383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1953284793719816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6172917691844835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5582421289236195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433585524955235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3865163776962388, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4994221061162326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.092599175784412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1953284793719816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5582421289236195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.433585524955235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5403647853551099, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14515915972957893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4090494152222692, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8602352608628014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1953284793719816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5592768346659645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3642836059078274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0719815711404093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5403647853551099, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0019749759222860153, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4438325303187014, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4642795819447425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1748516388619181, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.759569626884703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5582421289236195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4413664742145522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5134131589685034, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.445474282864526, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2887487436885225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021834793326997393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20519222292269323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.31998446470182906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6919131211248923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26555382802542193, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8455464274466917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8352278647399234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6473768426582829, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8361904532115044, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.507276691161178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.688793153779711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4621710255433453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9518829439490022, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.586169496941698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9446457554864588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3498227822811217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1740756052512062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.718342360728865, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8546094291931507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5438444216521368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.283340680109351, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8295880683852715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2813708756733793, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9721692263278527, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15270669461781927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.974059309376887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.413517430056769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.054149144572986696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.542449084557935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7555941818040173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.636916575941882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1845344743981485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5661419615684341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15659885521469363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41270703241155204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0828496506311445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0564006276281726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8870377847181685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8848021685283922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5366583339011683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.629381052938089, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1718874258776839, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.48344967681194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7427892815006166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16847860374369483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16979912525869112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8304421981419948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33916823222201564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6935474662744396, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9155133505499803, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4956802284058084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1336002230919697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.481976583025007, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6579650985060734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.111845615257356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7716213560616064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.294619248384542, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6472245688543936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9576481946032618, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.117352945261672, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6429704329100068, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2627846017260305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9452240919058833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7209687449130922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.878186163849031, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8438915021793583, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07380873952678435, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9213865220033365, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6542413276428192, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1860277315353112, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1927297551477867, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1903869816413906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1167548384485761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6455462252780584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7256082091323919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.040323304025899, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8978189357675466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1562904537243046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.42010281197292143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4925273031651183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2802534329522777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3544820987769428, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8169864732918886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8375102047050045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4049920164078804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41229918386335873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33103650832025955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13257825760565423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829532400271568, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2359747513342303, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6500093189938565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.116138778004772, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8651774017745343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8314169152795083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4245245605525028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14057039258018406, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.604690445265276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6675536097365167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0890239550010496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1883745934046823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.263023839434136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0531747630265893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7925576792500426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8946786465522124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7289790898296342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2852010405634688, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.015442152520394492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.401364302009001, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1549773477388494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7443020866625596, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6046593883482302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3536778622422005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6799178571787378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7119273881213365, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.121909900898039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31022964805398456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.894763064236342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.427617115413196, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7186380603368905, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6591333209960761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16284007378563103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6924535956258933, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0525213161849796, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9084103840608703, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5423342329211889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9745716611526711, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3061092150703906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2983795883801872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6732869262518969, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.6210691573187035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5050627574171604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.945639179382714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4247101451246518, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2571586447375658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.893542406677852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8479419700241813, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1101271301584754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9978900288927655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4247101451246518, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0201273913671933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02534542264085156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.346971909890167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8642961373457513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1161685974434603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7639754435344759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.236292119640627, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14627921386496429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03639300677698275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.022558561082074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4244886703277165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9682736250359818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7080337890136752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1988971654099787, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2049211917053828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.236292119640627, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.022558561082074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9564778209818288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9735272874577992, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7904780368128428, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.96728293488923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5486212186754638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1690811628885236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0201273913671933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.346971909890167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7639754435344759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.686145108556897, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5045213469601703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5050627574171604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 6.019752889090945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4247101451246518, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31156624214904405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.96728293488923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7484940702122536, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6327307927424304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.330652368515739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5936213079174064, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1762581837700814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03639300677698275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.022558561082074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2146312504818501, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1787878821431033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2049211917053828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8935227018868444, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0201273913671933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.346971909890167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.035362621938812566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.233668147893055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.236292119640627, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.004596056226110035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.945639179382714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3845057363021294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.137781082944823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.153975794988851, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2523376397527834, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1122394337875376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.346971909890167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2145440644782508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.141381693449099, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6536836987925225, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1762581837700814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03639300677698275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.8587769855020286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4244886703277165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2718547320985474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9610063167345997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9043139267872304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12814586050579946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2049211917053828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6139093469222403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.527732816028563, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3987249777568098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9610063167345997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8014496994063919, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.547207745300794, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1762581837700814, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27589951349126307, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.945639179382714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4244886703277165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3955460172983805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7144244943623654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9043139267872304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5732165756606856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2049211917053828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9609882488458268, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0201273913671933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1287818392199227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.346971909890167, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1263444579377853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4530046772773937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7463038050155764, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8055152529942391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2545082631339491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7639754435344759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1309567603715722, enabled: true}
species:
  - id: 0
    best_fitness: 21.626998011777093
    last_improved: 83
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10018, 10019, 10020, 10021, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10085, 10086, 10087, 10088, 10089, 10093, 10095, 10096, 10097, 10099]
    representative:
      id: 9954
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8025333550134962, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6874561184551037, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.3867795107081875, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4952482472471673, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.304702674622059, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9853699345627878, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.221997299821768, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.2392030046624427, enabled: true}
  - id: 21
    best_fitness: 21.626998011777093
    last_improved: 89
    created: 88
    members: [10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037]
    representative:
      id: 9942
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4462931338234649, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.058550063961687, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.10410176715033981, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0864403530458868, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.5813988854857037, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.9237600905559806, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5509949206419327, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.5835984115471895, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3870074354222501, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.330148116174646, enabled: true}
  - id: 24
    best_fitness: 14.910300907221586
    last_improved: 97
    created: 93
    members: [10083, 10084, 10090, 10091, 10092, 10094, 10098]
    representative:
      id: 9957
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4669317377353321, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4740639239120531, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.241855992385724, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.0466721329150506, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0396674588537165, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9909342758928986, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.49836491319672954, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.685765136463247, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9270076175965056, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.3210134338119643, enabled: true}
  - id: 27
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10017]
    representative:
      id: 10017
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0046238254101953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.0712360435899706, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.5918034978265223, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -4.883220634691414, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5125510366439887, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.7024134292722515, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.372583838496146, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.33491525554743895, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -5.2972479446040595, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.7656657473546304, enabled: true}
champion:
  fitness: 21.626998011777093
  generation: 83
  genome:
    id: 8311
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7649678008662915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4481581328235813, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4639862950305886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.060617539472037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7395012823179614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7147293575682196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.093413799407767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4181971816329983, enabled: true}
history:
  - [0, 0.007338372438567978, 7.338372438567978e-05, 0.0007301588385184611, 0, 76, 1, 6, 10, 0]
  - [1, 9.904085575119352, 0.16980878457895984, 1.0180843471831043, 0, 176, 1, 6, 10, 0]
  - [2, 9.904085575119352, 0.627040754543052, 1.5225896239192171, 0, 200, 1, 6, 10, 0]
  - [3, 10.331198113179328, 0.9670734073594366, 1.9435286889796946, 0, 383, 1, 6, 10, 0]
  - [4, 10.951795688199988, 1.6449664758624463, 2.317988461937206, 0, 434, 1, 6, 10, 0]
  - [5, 10.951795688199988, 2.053444917519852, 2.8363914452855385, 0, 500, 1, 6, 10, 0]
  - [6, 10.951795688199988, 1.4211658407059622, 2.058016794361732, 0, 600, 1, 6, 10, 0]
  - [7, 11.278970434039701, 1.8496382897920396, 2.4274493540472877, 0, 711, 2, 6, 10, 0]
  - [8, 11.278970434039701, 2.950537117836418, 2.7839813044896835, 0, 800, 2, 6, 10, 0]
  - [9, 11.278970434039701, 2.5795174107245176, 2.942917905344574, 0, 900, 2, 6, 10, 0]
  - [10, 11.278970434039701, 2.4438055723467698, 2.8026065875180137, 0, 1000, 3, 6, 10, 0]
  - [11, 11.432196865460732, 2.4810598087202735, 2.815644214308318, 0, 1141, 2, 6, 10, 0]
  - [12, 12.212249527384277, 2.305155233280889, 2.9475258919303644, 0, 1292, 2, 6, 10, 0]
  - [13, 12.212249527384277, 2.194824017134602, 2.8737646406769763, 0, 1346, 2, 6, 10, 0]
  - [14, 12.212249527384277, 1.995710706822753, 2.3580482306824546, 0, 1400, 2, 6, 10, 0]
  - [15, 12.212249527384277, 1.8434885604616509, 2.397293552598638, 0, 1500, 2, 6, 10, 0]
  - [16, 12.212249527384277, 2.1812991039321714, 2.348007717279553, 0, 1600, 2, 6, 10, 0]
  - [17, 18.456287290984136, 2.4070195200096713, 2.9148760099568154, 0, 1729, 2, 6, 10, 0]
  - [18, 18.456287290984136, 2.3750345530745216, 2.925813632278541, 0, 1800, 2, 6, 10, 0]
  - [19, 18.456287290984136, 2.5012504970070513, 3.3975213255923817, 0, 1941, 2, 6, 10, 0]
  - [20, 18.456287290984136, 2.1854008475453472, 2.9589286118890326, 0, 2000, 2, 6, 10, 0]
  - [21, 18.456287290984136, 2.762049251182449, 3.667106292163014, 0, 2100, 3, 6, 10, 0]
  - [22, 18.508079298241462, 2.9154773955610307, 3.728158554328239, 0, 2209, 2, 6, 10, 0]
  - [23, 19.359364260091304, 2.735771880790266, 3.816316373627847, 0, 2355, 2, 6, 10, 0]
  - [24, 19.359364260091304, 2.5635297613763584, 3.248607246221468, 0, 2436, 2, 6, 10, 0]
  - [25, 19.359364260091304, 2.2941124120962906, 2.933008970905876, 0, 2545, 2, 6, 10, 0]
  - [26, 19.359364260091304, 2.551492101494287, 3.368544403758303, 0, 2644, 2, 6, 10, 0]
  - [27, 19.359364260091304, 2.9333359015307168, 3.4120652252869403, 0, 2700, 2, 6, 10, 0]
  - [28, 19.359364260091304, 2.1790049393776956, 3.1468657256029955, 0, 2800, 2, 6, 10, 0]
  - [29, 19.359364260091304, 2.6017703634449414, 3.2999334324667613, 0, 2900, 2, 6, 10, 0]
  - [30, 19.359364260091304, 2.4770830996290782, 3.192170029586947, 0, 3000, 2, 6, 10, 0]
  - [31, 19.359364260091304, 2.6534819853188494, 3.270029467316695, 0, 3100, 2, 6, 10.01, 0.01]
  - [32, 19.359364260091304, 2.2455850415026224, 3.0918559407881085, 0, 3200, 2, 6, 10, 0]
  - [33, 19.359364260091304, 2.7520181383496363, 3.5862586505253367, 0, 3300, 2, 6, 10, 0]
  - [34, 19.359364260091304, 3.1054736290205356, 3.7898386123104477, 0, 3400, 2, 6, 10.01, 0.01]
  - [35, 19.359364260091304, 2.4637349093496264, 3.0831289349485074, 0, 3500, 2, 6, 10, 0]
  - [36, 19.359364260091304, 3.077225918079699, 4.111976313078971, 0, 3600, 2, 6, 10, 0]
  - [37, 19.359364260091304, 2.2246103067140655, 3.262728260797373, 0, 3700, 2, 6, 10, 0]
  - [38, 19.359364260091304, 2.6619847727085397, 3.4488797075863786, 0, 3800, 3, 6, 10, 0]
  - [39, 19.359364260091304, 2.7452713728620286, 3.4903965306050706, 0, 3949, 2, 6, 10, 0]
  - [40, 19.359364260091304, 3.2276519206265153, 3.864716894155248, 0, 4052, 2, 6, 10, 0]
  - [41, 19.359364260091304, 2.8875994958272253, 3.5229270901952376, 0, 4155, 2, 6, 10, 0]
  - [42, 19.359364260091304, 2.5406061759581884, 3.2660233481262413, 0, 4200, 3, 6, 10, 0]
  - [43, 19.359364260091304, 2.824875158266544, 3.4697262032613057, 0, 4300, 4, 6, 10, 0]
  - [44, 19.359364260091304, 2.9972595427820345, 3.876169559821943, 0, 4400, 3, 6, 10, 0]
  - [45, 19.359364260091304, 2.780990562909764, 3.5874870038711775, 0, 4500, 4, 6, 10, 0]
  - [46, 19.359364260091304, 3.53216711748669, 4.5059564608959315, 0, 4663, 4, 6, 10, 0]
  - [47, 19.359364260091304, 3.026076689857419, 4.210922593703094, 0, 4761, 3, 6, 10, 0]
  - [48, 19.359364260091304, 2.786762696080189, 3.560036192085623, 0, 4800, 2, 6, 10, 0]
  - [49, 19.359364260091304, 3.0810839931573524, 3.824449374073812, 0, 4900, 2, 6, 10, 0]
  - [50, 19.861250241458915, 3.19914528455629, 4.406579868245459, 0, 5054, 1, 6, 10, 0]
  - [51, 19.861250241458915, 2.7829809206612977, 4.227440552005808, 0, 5100, 1, 6, 10, 0]
  - [52, 19.861250241458915, 2.8857608355214865, 4.310890912572781, 0, 5200, 1, 6, 10, 0]
  - [53, 19.861250241458915, 2.936089593881979, 3.8850423550919184, 0, 5300, 1, 6, 10.01, 0.01]
  - [54, 19.861250241458915, 2.5588640163804883, 3.490636278069583, 0, 5400, 1, 6, 9.96, 0.02]
  - [55, 19.861250241458915, 2.5653395495792113, 3.567688830569097, 0, 5500, 1, 6, 9.86, 0.02]
  - [56, 19.861250241458915, 2.479202776062218, 3.742513453492035, 0, 5600, 1, 6, 9.83, 0]
  - [57, 19.861250241458915, 2.6604544747063517, 3.241525248186712, 0, 5700, 2, 6, 9.72, 0]
  - [58, 19.861250241458915, 2.4724627550023457, 3.1500714949199264, 0, 5800, 1, 6, 9.74, 0]
  - [59, 19.861250241458915, 2.0415045115545056, 2.9979359115601034, 0, 5900, 2, 6, 9.69, 0]
  - [60, 19.861250241458915, 1.9456397119418531, 2.9179913112842613, 0, 6000, 2, 6, 9.71, 0]
  - [61, 19.861250241458915, 2.1777926282894553, 2.835678293544092, 0, 6100, 2, 6, 9.93, 0]
  - [62, 19.861250241458915, 2.0547164453201563, 2.7672662640344097, 0, 6200, 2, 6, 10, 0]
  - [63, 19.861250241458915, 2.0004930678103845, 2.9808041137757844, 0, 6300, 2, 6, 10.01, 0.01]
  - [64, 19.861250241458915, 2.3109571200034495, 3.551429862481257, 0, 6400, 3, 6, 10, 0]
  - [65, 19.861250241458915, 2.654895245346592, 3.5253226275053806, 0, 6500, 2, 6, 10, 0]
  - [66, 19.861250241458915, 2.662957903144957, 3.65208644513702, 0, 6600, 2, 6, 10, 0]
  - [67, 19.861250241458915, 2.5401483379033682, 3.408260801236336, 0, 6700, 2, 6, 10, 0]
  - [68, 19.861250241458915, 2.402545183092031, 3.2966960269637173, 0, 6800, 2, 6, 10, 0]
  - [69, 19.861250241458915, 2.4848765197541653, 3.3372519120684703, 0, 6900, 2, 6, 10, 0]
  - [70, 19.861250241458915, 2.5769697733450245, 3.5489547617358914, 0, 7000, 3, 6, 10, 0]
  - [71, 19.861250241458915, 2.3129540686018957, 2.9896002311652987, 0, 7100, 3, 6, 10.01, 0.01]
  - [72, 19.861250241458915, 2.3864374390976373, 3.232763360293811, 0, 7200, 2, 6, 10.01, 0.01]
  - [73, 19.861250241458915, 2.283122984068023, 3.1550649027603566, 0, 7300, 3, 6, 10, 0]
  - [74, 19.861250241458915, 3.9129338068001234, 5.415382608094793, 0, 7430, 3, 6, 10.01, 0.01]
  - [75, 19.861250241458915, 3.450558981117731, 4.385257504777051, 0, 7534, 2, 6, 10, 0]
  - [76, 19.861250241458915, 3.124830599622702, 4.1892482897143095, 0, 7600, 1, 6, 10, 0]
  - [77, 20.629459251932467, 2.6017901233158147, 3.8927927309486177, 0, 7797, 1, 6, 10, 0]
  - [78, 20.629459251932467, 2.1205519542044375, 3.200220265670126, 0, 7800, 1, 6, 10, 0]
  - [79, 20.629459251932467, 2.4524025002622145, 3.2600399744625856, 0, 7900, 1, 6, 10, 0]
  - [80, 20.629459251932467, 2.5974839902818347, 3.705432294509509, 0, 8000, 1, 6, 10, 0]
  - [81, 20.70821338369114, 2.6395952557760256, 3.793042542677562, 0, 8153, 1, 6, 10, 0]
  - [82, 20.70821338369114, 2.333643541344783, 3.452721779824761, 0, 8200, 2, 6, 10, 0]
  - [83, 21.626998011777093, 2.522914177510369, 4.057421809725902, 0, 8311, 2, 6, 10, 0]
  - [84, 21.626998011777093, 2.101012922014829, 3.330055375940287, 0, 8400, 2, 6, 10, 0]
  - [85, 21.626998011777093, 2.6610080041226314, 3.586419304167049, 0, 8500, 1, 6, 10, 0]
  - [86, 21.626998011777093, 2.263050225712326, 3.2273304629978212, 0, 8600, 2, 6, 10, 0]
  - [87, 21.626998011777093, 2.8634801328123807, 3.510546257784998, 0, 8700, 2, 6, 10, 0]
  - [88, 21.626998011777093, 2.636651348562539, 3.4431895124451244, 0, 8800, 3, 6, 10, 0]
  - [89, 21.626998011777093, 2.4744445101752857, 3.1032245013185054, 0, 8900, 2, 6, 10, 0]
  - [90, 21.626998011777093, 2.200712708977921, 3.1519027558132566, 0, 9043, 3, 6, 10, 0]
  - [91, 21.626998011777093, 2.267782553939921, 3.120857353974928, 0, 9145, 2, 6, 10, 0]
  - [92, 21.626998011777093, 2.133855329700336, 3.3733747337205426, 0, 9247, 3, 6, 10, 0]
  - [93, 21.626998011777093, 2.455214140592509, 3.5517416282428504, 0, 9300, 3, 6, 10, 0]
  - [94, 21.626998011777093, 3.746095999493258, 3.818058002366361, 0, 9424, 4, 6, 10, 0]
  - [95, 21.626998011777093, 3.0296084166733817, 3.8177535497762003, 0, 9514, 4, 6, 10, 0]
  - [96, 21.626998011777093, 2.75248725203178, 3.5380907092531935, 0, 9624, 3, 6, 10, 0]
  - [97, 21.626998011777093, 2.91147993433531, 3.6757931479633843, 0, 9700, 3, 6, 10, 0]
  - [98, 21.626998011777093, 2.573204558409765, 3.428830032314786, 0, 9800, 4, 6, 10, 0]
  - [99, 21.626998011777093, 2.9541632933958892, 3.638257477111246, 0, 9900, 4, 6, 10, 0]
# checksum a4b1172d0c161fdb
