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

rng: 14065166045887714225 10802536794608678119 1833726867490430192 4067103315384284678 16830340404103361408 15222549417616402262 6892329914940286023 5641821540624890283 5797656417548896227 1335164685387527657 15920635040266924569 16503854152433065124 16488512925197452487 16987043923009421673 15456054001233423611 11215908246280714824 9440752918207911591 9320505685510455571 1176900333793703565 18241357164448928427 7349501273718083774 976148449234347251 16025756029658013371 4948438532219823183 13195242831736760409 13096229532091374551 16077393412503522124 5635455491686639008 9288386682563836854 13550892382727808125 14267033417325589457 17221635138470066336 8244480089890490452 9011659992858443677 2529179890374969498 13570533576857359946 13199148227580446490 1175423370632291632 9630693765030069469 1139136668496412780 3391412775920939488 7169790635906472589 16842865328744153956 574535005744301481 14269730481042968480 11600696889844384712 6866421586584743755 3442693674836804074 1195055590322148239 14956890930517365061 4780869628161758765 4714137044239022980 6243081638078224495 14138211291466866701 13255835641161624107 11167308746333151627 5317369257171372609 3449309350834696497 558362485794339753 11282520400541275269 11099854007036673814 3066292192857207183 8602793504142010957 52945784732781658 18397771496252501676 8052048849039664854 3168041744519061126 396789319699445789 649418555768622891 6903053966334595925 12279108522053073410 16134768329610184500 14652004472983334271 16159071972233887166 9300888629651376485 13010181132444862548 9219114447243223734 7159535931248663697 4969230291026476893 12393624618780850101 16315980499295950725 18152149153121370598 6118804448129322195 17283060704890029383 10488977243675999611 16680245285619636011 17882487934722477483 14103546601756995341 10698326936990122011 113496818345101732 9174511560598476968 12904037171987424430 1331417937471080059 313235532464792190 17326037598025160018 14008242566515991435 11997793423707911981 11811058100487511398 1781142356387312567 5239791953687175066 2426025090714487328 2187042223194500798 14338084105062214405 17245594732004298677 5163209926856037726 11343534910580283003 6282795039929272542 7421095655916436943 8616479263753668788 3812358856186562695 15521612598587388998 10244884998626070816 12965286033835322247 15522635804315220107 7850526604582304615 12096653687229563772 17745275877985722086 1841151072099350192 17371718344674429465 2748016423840821363 15808052064326324356 1632439968430742286 1912491377809702685 10370428462950850137 10452559519031694168 17397007562463706948 13261450935718761105 3871826349616614210 12369196921614385664 14838234820438995841 9409670830190253630 14476987303289627009 15397850757845045503 15355013331911259556 17634950705576116940 12302735880808191165 13885800838793215943 8187138180851834885 10395001708702016823 11349463828545052581 11211336181595281913 10918542325403689724 5366524765048839900 15339333346333287390 5819103160931357151 17393766479580991106 11577879731411342267 10496087680940702014 4906860804874276758 13649468294007044939 998438921281727156 13502747627800888219 3679638849926808025 695294529983070377 5797126825145822942 864060439298221790 2931090915551062421 17056463707294232179 3305446094745411194 1172353526740931940 13370634917340266139 16283177011210780477 5083874708774923926 13364198474843963487 7161023446054903265 8142678414717039589 8523457192701796503 12570199243351536142 6060022098434787432 13497653026610640806 1918384748851752540 10499942088158012463 13469021694365492913 6170373888861197994 9058952979183883847 12946191906310036288 16738278279382015503 9094394800214696339 12380421273316856128 2569728235925448813 7904865468197055712 1357495572555314142 14098854544601204361 17645854278833838530 1827569852631882347 13770473600344564920 2905460973960990846 7176380800137588340 7521020435537387682 14835026772475244902 18129227221810231067 4916038685708202385 15503646836714591870 6078865193005239719 1491103313022789411 8527394691416531965 3470314501923672275 5396965176590860664 15174394829801329923 9148918481168589001 11998139553551161178 18012651708932589659 7533279724706995084 6645893213541556057 3372939344928577994 8370264770308053225 2415122839081062128 14946726481796264911 5602316757842517495 14392206940308019942 3544708686785411462 15583807759545637756 1659895170124795852 13395929295424564444 10500246269228486438 3098159188713151481 13450697235752032879 17805731303328695141 5065208988238863844 2650858004655712828 11640624300615188817 9169865509975972612 6766498629918588268 3229591878089135521 8034785000185345840 16044914874616707499 11166434930100390019 14212748752481475987 4254962732998556084 3271651403209809079 17758858778961027316 11112480598578888149 13361897702136291884 12041826446345307304 6279120276231292855 10298626228490314217 16672002499853453798 3857836606669597628 3162847793274175457 3441916554669593523 9080542602747759371 7094523092054705913 2525391334798492739 10888270053922407967 3218728411358005852 8249582487694461179 15695225533042624997 11239245719815272559 11788263676859950204 17306623153898587439 16506986497764198804 5078224003674387515 9500857240913746824 16314943482245130197 6034422386723737182 15150834793997401451 16478415904842030886 10013903368471999451 9479667050050167739 6767862523115153892 16100435115123718116 15847174945179980773 6738405530279828083 3755303917839504606 8717701012991949403 18192443012960511256 13400181128060737498 9462094010183061516 13096798123014045417 18028991393559269220 12497863978555286688 2664932400160554378 12403742314214894465 17751105741638941121 13494270395525454410 9387665050518460375 11881061846488942188 314231939212294439 14931979664173555650 10095076509683340729 12174113068855461271 16691605472989779856 5594321850531251614 11897971997594296862 15235606731099472846 10818090935056108713 6844084730582460925 3476403875102954786 13653007419806399047 14272941548330990097 485901341908199695 1656587005453333106 18029852116953818115 1157285826050450846 3412425480945449976 15853884457163116836 7361518497702176874 9339819348184013872 5696905764919350939 12112613925168999050 3868162584168059568 10310835852578139586 17011988483180130594 656219952938106109 6542256564716067353 8166178207811448794 16120830815029830183 8959436268827621749 10323278109170558666 17049126259110893965 9006067677609492728 15866366353854322415 281
next_genome_id: 10100
next_species_id: 41
threshold: 6
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13], [9, 6, 15]]
  splits: [[0, 6, 9], [2, 5, 7], [2, 6, 8]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7546798401103276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24377637249857625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3173448596366923, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6198710432871344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4418205435734142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1521939297681025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.415499954379215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5759073037996336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.055638732106026545, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31591619540293037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.324359642459934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24037355277226163, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7175935660061331, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4418205435734142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0237864961355954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.040361246262154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.000064390857177, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4418205435734142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0237864961355954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.522423048082046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4820578583936752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 6.433604840623698, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19407093890753366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1360037988328724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.431664885752528, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.819426251833691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5267698178681957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.445996103975828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24540520831668422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0842245742668648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4820578583936752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4520610332897794, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4998712631700013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.680688901586698, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.687409990561486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3094057840830111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0842245742668648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.761710270517355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2553620841653015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2750492189224726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.585092461402748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02195696303140182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.4576500916465545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5162686011840931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7546798401103276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5797243838133301, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2789894529972134, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7640184748806903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9494120933617209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6427239775992871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34077584534161176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.48198210835093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.9912226934568205, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31591619540293037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1521939297681025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23085278120222075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8117743008352702, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06042906171406223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7175935660061331, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4951737446672975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7714931880844786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7819202965944012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.05067273873713085, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.637338890669737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8408784196913275, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6182239404977934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4638910297406168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6561504744685008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1370781421955605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9911845579489291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6885222124757946, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08180019420721696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9596440585629002, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9569466716034354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6839046111820384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5320833946511307, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8022260480768978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8979968156710555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.949530180736018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7056538547928559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.70827683361545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6182239404977934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7216098901905104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.05287168671716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3652814227198791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7211268108607323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7338482041902915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0324915361480231, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.48198210835093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6160589127331837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42670890529170147, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7843369911366049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1521939297681025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.034740436998309226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4820578583936752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8979968156710555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.949530180736018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.850684955457625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3051978163114622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.408498002031655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.76375418188182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.163243884473281, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4013746110238887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31591619540293037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2577033176569745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4279755673770944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1979540215923061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24377637249857625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7175935660061331, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.953087136134672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6547092697756243, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23449669532705406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.436648224445043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5347872683113233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8215849998491771, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.9299787653949667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3759453068216317, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5918587558481498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0237864961355954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.593000193575984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4456803734310353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8739192097387349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.340056632702325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33634638452773014, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7715533554814265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6182239404977934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6224967118250904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7742110566816085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.9480686652206884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6583293221037623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9494120933617209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2451014163174874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.585092461402748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18883488810358467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6203473005805547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5125510366439887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2942470935110526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.525530202647674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2507062378562073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4418205435734142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03144399680380677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8489297378777594, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6726132001991498, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.819426251833691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0237864961355954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.415499954379215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.008243772824922502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.043878873341108, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9628572322423496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33198897433359564, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.949530180736018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.9480686652206884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.547307652078046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4820578583936752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5812956284105053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18883488810358467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13599838394583763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4271832662246572, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.494420807820654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8304669232710475, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3772560766635473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0800078626653606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.7997420089182667, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0200348990655934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.062814954436955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.862399065094435, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.815257442053671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6954041410418372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7403712813196422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7052616714564097, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6568689580539526, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.5700322581443427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.164346131125457, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.39561539414578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1236811844560863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2795255549384481, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.318180092316826, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39263493479570477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.627193163864513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04860759789944494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5096693251116553, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4815842132738445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.35288505653950253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7763573718828423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6733246252685137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2519247524453796, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3790053142788856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4417075961328454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9972667675550673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3962580083123887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7058444048156658, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9586233560472648, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4763556506652982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.8648913678468553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3865163776962388, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2940272047627714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3050405032902669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6249988497173153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2367879578948735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7676344968898496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8929930935117509, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3326894449976288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1473778826080746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2774507100027429, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.031069694503694123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7453358295039543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.796454192051767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9901075443353586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.94007465913986, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.661026761260683, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1421231628671289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11179240554250458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20519222292269323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31998446470182906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.115335942710287, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14570916589541935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6386795961929357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39263493479570477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7000017543357067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23028573563435992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4781322381065113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8870361530766169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9385113074874616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.032430589388254355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.103523959163588, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2888965867053952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.180094772166137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9322896004777887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5352367408352794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5245276102753067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06148669543391572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22761663993382442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2301190993328823, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7763573718828423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48792691551891976, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.94007465913986, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9928494609187712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7555941818040173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14313381970980144, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39263493479570477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03553691801726629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1965988689049891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12371321593796197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.662866507004885, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1510412503694889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03888365415872175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.1692592662314105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10940464133508579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.174709943916947, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.199686701246936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4417075961328454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5649152295192322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8912816443807956, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5333184995852835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.281481271947594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5794791327328794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8928648486356148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.425719476793803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6049010247558044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3445984918171652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1099276098382895, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3757355442643633, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0133770373362285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17385999657520204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4534018627787475, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3136045135507858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7618674055462074, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4139141035407978, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8996234765805415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4815842132738445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.796454192051767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47834602160332207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.94007465913986, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1906125339450644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.785809164015051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04860759789944494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13482275782166403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4417075961328454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5828413745912798, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1562904537243046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1314214455315996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4161120307030592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.00344044560580814, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2793831630082613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.918667833872609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6977883407717018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4505499585599993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41229918386335873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.357285711542815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3637082283306698, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5887860809671075, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2359747513342303, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7551049879497007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4541694071626627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7900086392999068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.784741651181167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9932489251965224, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1751734713469457, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.377344029359214, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8457276014128172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48069644568440556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.473482476784709, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9043985268087393, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7984215642526763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.990253619657861, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5119075901246994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4786751790350463, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9430037385838111, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.518333387428661, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.783317137913194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7157344097576872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6625751126866182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5734169930263693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6976170344873984, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.3445743847973475, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2297854431912802, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.025773146340876407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9331351757389164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.401863474555229, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17776836543438523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2564385741489548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.782084762627985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6529122413351578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0009286127495196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.254042594591234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5369396782724027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3596880320755758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7354867994275133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6098000837718387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5633043479221833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20457138129241392, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8439635895557986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7647606058371912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5754478174917516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7251412785861533, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2592218104108054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5656072204645404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9500441373522497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9564778209818288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.879929250495001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38303047593591316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5582467700153853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6091666816425905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5599796089115733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28368991186966097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6375627128070205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.830987613006538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1764572288417672, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8289940647320293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2890011212803714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1875357419947523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.352285199013199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49785780259286117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5096262607841253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7143484742658632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.8651583188307725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.9885562193723145, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4475265166466262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.119903567801984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6788302634499339, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3480174239340137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2547378681438657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14279272127532272, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.489551782794562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08272290408681376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.808467804829029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2320648541426733, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5993310544641512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9491837190737438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16503703157818356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9814339995638033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7082561208414697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5511803202817589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8305317023034238, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 1
    created: 0
    members: [10000, 10001, 10003, 10004, 10005, 10006, 10007, 10012, 10013, 10014, 10015, 10016, 10019, 10020, 10022, 10023, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10035, 10071, 10073, 10082, 10085, 10086, 10087, 10094, 10096, 10097]
    representative:
      id: 9930
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 6.004329773500364, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8002689212889279, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.029497711213624878, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 37
    best_fitness: 9.845807202266688
    last_improved: 98
    created: 98
    members: [10002, 10009, 10017, 10024, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10083, 10084, 10088, 10089, 10090, 10095, 10099]
    representative:
      id: 9983
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6986676269844434, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.548355988597282, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 38
    best_fitness: 9.906673524084406
    last_improved: 99
    created: 99
    members: [10008, 10011, 10072, 10091, 10093, 10098]
    representative:
      id: 9919
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 39
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010, 10018, 10021, 10034, 10092]
    representative:
      id: 10010
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.2750492189224726, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.585092461402748, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.02195696303140182, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 40
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10074]
    representative:
      id: 10074
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7900086392999068, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.784741651181167, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.9932489251965224, enabled: true}
champion:
  fitness: 10
  generation: 1
  genome:
    id: 176
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7627683379937562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3420083151119988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2187171429902508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4941926716511882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5449167417610489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35266795962169173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9558245226593578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16838346391740933, enabled: true}
history:
  - [0, 0.0067346770049018425, 6.734677004901842e-05, 0.0006700919012848173, 0, 76, 1, 6, 10, 0]
  - [1, 10, 0.1714885894991679, 1.027830057370921, 0, 176, 1, 6, 10, 0]
  - [2, 10, 0.62549481874632, 1.6568279758690454, 0, 200, 1, 6, 10, 0]
  - [3, 10, 1.15274832635125, 2.0985473540629145, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.6701652616379372, 2.4380627719389634, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.4522807832263174, 2.068528237095149, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.7643199139217927, 2.430431450348271, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.6291646080046478, 2.088848291248442, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.92246393086392, 2.2821433272575957, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.4119237099074278, 2.8058370822444325, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1740333599702515, 2.650278967889229, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.832151075250073, 2.531419035478109, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.1437567810908043, 2.7398229479640537, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.847740277386279, 2.5673998223773644, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 1.837784725694785, 2.2022852311984233, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.0706984908670147, 2.520667144537512, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 1.7125979962697908, 2.3034732106161417, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.3467140095617722, 2.7433348505137913, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.84348571581725, 2.388746834739338, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.1853575367468183, 2.4924367033289907, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.6084412630908667, 2.144955596125697, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 1.8533291468361526, 2.494420268601938, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.388710499466715, 2.9014752287227243, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 1.7723934391455527, 2.4932143901516453, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.220418231792238, 2.793023174091938, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 2.1362314150317503, 2.6258994399950626, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.047831829164912, 2.6024283112976856, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.093596277912432, 2.869613911517518, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.095820689753278, 2.720601303421974, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.1295635375176207, 2.426407266095551, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.4454197097053685, 2.910678542931132, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.765701822820364, 2.4705278975504745, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.6057510743919017, 2.7638201453568003, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.2274844452466955, 2.41381919724859, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5481630444627625, 2.7133949015201737, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.351734707024224, 2.9823198736423433, 0, 3500, 2, 6, 10.01, 0.01]
  - [36, 10, 1.626471604325294, 1.9592846246895261, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.2880516131211253, 2.6103840949866783, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.5077971023756023, 2.806295262886799, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.0555698797129307, 2.376362959038119, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 1.943000998127068, 2.3212697821419663, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.2526480096562125, 2.338331130067296, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.3689204929589955, 2.6168449199108994, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 2.4781473479477554, 2.7321284008038136, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.0422101800310193, 2.5417495431194017, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.6492696736492087, 2.6351442950375983, 0, 4500, 4, 6, 10, 0]
  - [46, 10, 2.939660565207804, 2.787322595046006, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 2.835271559488116, 2.832679536669774, 0, 4700, 4, 6, 10, 0]
  - [48, 10, 2.7248676556595717, 2.7712376437941866, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 2.866272329379663, 2.978019219388383, 0, 4900, 2, 6, 10.01, 0.01]
  - [50, 10, 2.269156236372455, 2.605329749191739, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.831315833205845, 3.1868886188409573, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.6762412582440898, 2.859223286685451, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.88344192791974, 2.924506234319336, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.3040356878506008, 2.655173507859648, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.447943519263469, 2.36165623749596, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 2.7789399756661997, 2.681165862167993, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.5497931186879352, 2.6595826986692366, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 2.2071276347810103, 2.5019844533664353, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 2.3344129879204267, 2.818835782927673, 0, 5900, 4, 6, 10, 0]
  - [60, 10, 2.4137873191178825, 2.8651307496866827, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 2.6791363514306687, 3.0789121896123373, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 2.529027310613972, 2.9638059411429754, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 2.4145138734648084, 2.625492428096605, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 2.55426403286778, 2.6030516594466824, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.468751127752352, 2.6054699138629327, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 2.539606065977309, 2.7477363959397714, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 2.6135840810494835, 2.679021909527921, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 2.258182120639145, 2.713783869338712, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 2.705570239896153, 2.8986007817154387, 0, 6900, 3, 6, 10, 0]
  - [70, 10, 2.938510297351803, 3.3147869783356203, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 3.0940856369513314, 3.1407820433248568, 0, 7100, 5, 6, 10, 0]
  - [72, 10, 3.068230645083773, 3.169625191178088, 0, 7200, 4, 6, 10.01, 0.01]
  - [73, 10, 2.8165277835444105, 2.8327608624367406, 0, 7300, 6, 6, 9.98, 0]
  - [74, 10, 3.323814822025815, 3.2312701329519005, 0, 7400, 4, 6, 10, 0]
  - [75, 10, 3.110137085618025, 2.801102878875267, 0, 7500, 4, 6, 10.01, 0.01]
  - [76, 10, 2.710187177611761, 2.80976492463441, 0, 7600, 4, 6, 10, 0]
  - [77, 10, 2.833029828520241, 2.8241320062060953, 0, 7700, 5, 6, 10, 0]
  - [78, 10, 3.015198476716577, 3.0746861843287205, 0, 7800, 5, 6, 10, 0]
  - [79, 10, 3.0616684281805213, 2.857994884284599, 0, 7900, 6, 6, 10, 0]
  - [80, 10, 3.039173356637054, 2.994348673986576, 0, 8000, 4, 6, 10, 0]
  - [81, 10, 2.843171658207323, 3.0870411880831368, 0, 8100, 5, 6, 10.01, 0.01]
  - [82, 10, 2.64900774347593, 2.986717862621064, 0, 8200, 6, 6, 9.98, 0.02]
  - [83, 10, 2.592561133030853, 2.736433248739654, 0, 8300, 5, 6, 9.94, 0]
  - [84, 10, 3.2065648716542006, 3.2655122392302984, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.6924772742895278, 2.8184309017909057, 0, 8500, 4, 6, 10, 0]
  - [86, 10, 2.426712068665609, 2.5044142195, 0, 8600, 4, 6, 10, 0]
  - [87, 10, 2.553222518731261, 2.9480543237524923, 0, 8700, 4, 6, 10, 0]
  - [88, 10, 2.3618349208965963, 2.598022891249978, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 3.0560705138200843, 2.982205912464069, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.829636510770243, 2.7962257553170993, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.891151278386155, 3.2161836066562506, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.3412639552141825, 2.8235533247003493, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.3861397367083366, 2.547851920112154, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 1.966259768572518, 2.37999190999626, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.497404554247534, 2.6893160607963225, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 2.0781489420897943, 2.5025443543627026, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 2.0489078658735163, 2.688624212738369, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 2.720360236325222, 2.742924861610446, 0, 9800, 3, 6, 10, 0]
  - [99, 10, 2.5199801522466823, 2.7912773723025532, 0, 9900, 3, 6, 10, 0]
# checksum fnv1a64 cca48297dfb6feaf
