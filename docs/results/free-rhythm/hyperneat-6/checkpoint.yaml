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

rng: 8003310396183780914 5154929809174910428 15227369600648619458 1459843844311107560 9275134074479104120 8951740813497770981 11401775733495709927 8610455060038861307 14350510765284237858 4549931350090027955 3138905220704322632 15766740439830365404 8800157883197243197 57287202733162140 4897155663317696001 18174432682557698268 10138349071491402900 2737836638931440677 13836303296256562351 16941955822277056117 6479129942540336942 3434505383019401670 6267191350848281143 16279097134260513168 1646585864093937221 14110646529442899392 16843630818906008676 17018095765599890202 5842226505346523169 13376593299515853324 8343968365358138690 7725041153678039426 14793302870941816247 12820091001703821633 1940867528366044513 17701377565729792140 15746264503758771410 7838220450103679971 9396026536485008919 1513562853587582694 7855869975669402980 12718597652070481014 3436046860862015604 11031269722567603125 3987456284625812571 9153409962644632601 11730424901411181862 8549405949467374333 515367567356093764 4173536364931988344 3055095227276251451 6181350985596455927 18292298592554386119 17532761367833968471 18435651425469463337 13493296232409713554 15681948034499650310 13531959370112259881 869331910112959111 18394315410131580483 5403978812033973895 5917550296390010072 6840681918733505840 1474784867939500128 12872782826411004323 7252697207035585849 2504257470035492543 4052579548033387260 15250669581502478893 4599075340724026440 3989114624004165717 14395685694809376508 16695792456000069431 11563106798797010806 2802675206569730415 8648965809861903866 12730433390628587124 10981457749321944581 17977694312054247193 720317518375797068 12036898376722057877 13090971637109461101 4963492004553781566 7685913399918901860 15904342622595720981 4585498059925079472 6736722514730227282 6540720701456628213 12540963115140764377 11107871505502288787 13308450920043038400 3850046446852741155 10487565876587751456 7438326232422346334 8771099792060119678 4704645245003674669 15573994032616904097 1065580398551818211 10068417209203871009 7011944727601806664 6778051840389792748 8641160410879342459 3153580814273089061 11734447467744172985 3574874867624356284 16249986752120175414 5470953714901536 4518617029793824633 16684409040642349885 1509527313814894793 15080785765087680103 14389248588369147843 486416853536304771 2045154782170084559 12961080980048143772 3358828175653489855 9342109497906876518 17617921428744546511 2640234842805053440 17753718542874387518 3087399487272531741 10031899128834240064 11043411699736353344 15229708636152113937 13712588478643607723 11705134984594492862 5231829989724128179 7873198050217520699 4582601410209180304 7865498685136295761 7168547840516595826 13872595835075893372 9191745379634443202 2176131254377659545 10377002887290093184 4004594547702005935 5651135421204373376 3251836942486303096 12374558041272066657 9505730899972136733 5380859406835562625 14074555489495843231 9512932467266609726 10697626352973035359 9947395757847764612 12252757444589611709 1169564669824152497 5727002934476314263 7593709335832364517 16718922424236067089 12161886175250839287 7580725598171940023 7472168860749558382 3222258689398795487 8085306019052652553 4757375433135329072 7491351034695612159 16671772568333485330 16670940262563498204 11319227812181760384 11850639289183627081 12791663559849161934 15366143584335454381 10397145525603139450 12601372206369822244 9824165257998507458 15972538969257761114 15792546619161051062 8201438266944702226 8596009608731658044 7825455479415885266 9137663273832477183 18217839045368893950 7769423644276536809 13701270554428129167 18197787382202867596 6747903163941837218 4009496700322637492 12477509263176279690 14524550172865738026 9284955521062213877 1036845419206201519 6404933281726092069 5404734150672892496 3500525287180324710 3352119000525762430 3231772637256214114 11958757304117308833 7770835159717772662 9244935511825646842 14966316289292487907 11416095749457406433 4940529208960761996 17909336280833858090 11980042106998189496 180766820489986605 7779650090670607553 16746237429402931642 13612530475825257997 17832874095693732401 3001129330047107467 10850027647372555202 1745686198996626178 11724350337963868168 7368621963830111418 4314513632501009075 7022897238862161893 4162326593864447036 9569121926148843955 17339729143665545632 4618691199844588428 6716012431410137290 8074647592238282749 18138209793120352664 1669503659976143218 4316174688517017602 8291332556925020668 4753496651178005007 769435851488905375 1656320837235136839 14708241623409746641 36855372593635530 9708091099322136575 6939346929472501630 10305648069320106670 5055725290808676150 5886016102238015414 13575494205601704805 10084805074131715828 17403650365232699220 5032166513182964871 8703918577724363510 4833829373069968570 9446093561081556288 5219805914476342497 4128723472037429757 9888294693247903861 17315132142360174671 12613292807356458983 10932692489125941066 6156155927121398108 18036267105908069511 14589933176521077011 1271055673140364489 2307965412347133889 16149017105774607256 7432510709300325955 22877756890550838 9054580791134866494 6190806030033378477 15167249527091528745 9979514750659664578 11078679288506894495 3548219686565205 3447235957583442383 837870100322032234 14832327360986862261 11194854689502630913 8614152498169431737 2568753008530596889 10860209811738688870 2076446674761621206 1126616552828666654 2851495348318684306 17320533163287774146 14396304091168009522 14584098473716696632 12115084676029617369 7585635614817595854 5904206123330378491 6618147998837097665 12963211810697018822 4731199611067461272 10334016818224750205 5396694350305057620 7111499605081600673 6996048777714219026 12173101872598639101 2621345451394862820 14687664914597694577 13735964028867045554 8345273077026878710 5636312806495608955 8249490216761310022 13023390801172673222 11891003312023704739 6720347980559800061 9220727065518592390 2824878175015132526 14860972870595615048 15898381401543877544 10757785901517507913 1533660957785462679 15188078409311813877 2520473127553563862 5861176204009748183 16333436019875946665 11187136400446137142 11790168795206196702 17548986606540820053 16864529065621255329 16988429452968958552 1118992086073992606 17482472868586957160 8569640497292104901 1619157340939002102 9466873698071124995 12907419897134724024 9240525074801476313 10839193304850027959 12922979802512857915 1478593606069469225 110
next_genome_id: 10100
next_species_id: 16
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 8, 12], [2, 13, 22], [3, 5, 3], [3, 6, 8], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 7, 10], [4, 11, 18], [7, 5, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 6, 9], [1, 6, 10], [2, 5, 8], [2, 6, 13], [3, 6, 12], [4, 5, 7], [4, 6, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6116222385700429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460115723022338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4019769017985722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389328501906729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023349366189489018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6071560049369321, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3651006731758992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6094643914363481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28624691140236924, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.486881064394214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19071126985139086, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8008980400579586, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8200740214249009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7689403542491655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5765708052546592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5780066551153863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023349366189489018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.46629379952503236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9301623229605762, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09706676332123942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5685124582195161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6891325580754996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8064818009486423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1369653265832578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9939179041392955, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9950007702329338, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06670087675033522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5910878599588427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8429376735373938, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3448373732200892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0267112861790224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4321667877575366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4206494468428658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2601369882125573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1565799832928851, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.950360723817609, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0207114842301745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01405359554114153, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6668254925123909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0893147587059329, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0217443223256515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9067963420726917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10781226136185817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022512787751793162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5816347533911495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0988730038545542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5304955926090947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20976037887307436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5297720817329474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3994427203386792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.385409966134362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4257143807272064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9162251451413352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.375966114801348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3879122446365961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.2629058805865196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4643067479205336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.234065882178007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5531236343959456, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16585896994960925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4074082222672485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1257066518755028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48823162917354745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03021597580131946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.285624622371087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4602427578147186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09706676332123942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31656575483170424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5816347533911495, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7923758401506238, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.737234148590766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8064818009486423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.670585552578871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10087868111239989, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3800103461032451, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4338280187157506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21842002930670446, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0682466988512449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9346070070432088, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.571102653790509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.375966114801348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.311492845344559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3314255694678826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.580136335199758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4538103630993566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.311492845344559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.026460512045947, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4051422500124082, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8429376735373938, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.617600161127593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1384710609038615, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6116222385700429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460115723022338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6765755081276009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4019769017985722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.817998234161091, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4896384403056933, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3994427203386792, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0457727544825661, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4304032573957042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1830505229798673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4257143807272064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0474485441494708, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3879122446365961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7844356900093872, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0662072638738294, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7215903559504577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529712799451292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8343942296970199, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8200740214249009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8654412660360018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0550987642168022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24334156882808322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26905981767009823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6802424040665674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460115723022338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.621455938946396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4019769017985722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389328501906729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.301959210244256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25922039697363763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17879646462398222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7499193432921211, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041011849662216715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20037638791478965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5229572696348995, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6445368735418936, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7767637267373982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41728557761236734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06288682329433795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4643067479205336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5735246211898473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48836012943423157, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6418889566937467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6945723705875, enabled: true}
  - id: 10028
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1120124217401504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35656758167535807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3432634562351506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3651006731758992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2184306144496393, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.571102653790509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3984233094279363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35993395706314985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8863702762759529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8318399544018478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5235786835307696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.667905372976615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14355961287648178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.248819745734828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1665232021301674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8533202917879362, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48343587931610266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35545314870757955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7527861278211212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5999994553571546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9301623229605762, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5780066551153863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023349366189489018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39778447949716217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05627266432910888, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2986917572768215, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5422839102605068, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26212017436668844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6223494597619994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.564296310700393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6528874850563694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6447552851091582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.556656432180635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08021114030006857, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529712799451292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14773909396936993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44522698409157824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7319158549968203, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.589499788400463, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3452572259435416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0760779525696533, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0376769611272916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47160373270942624, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1607828470507395, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4285780424618038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3432634562351506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2396967899434822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8058487877719169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35656758167535807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6201640157203949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9420825532342723, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03021597580131946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23161824348765456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04421647009301555, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4236100683735508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3961680215952412, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.45481846277358645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5368407921358117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5493172915083002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.558354518751673, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8654412660360018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0550987642168022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24334156882808322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4050917255659321, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9771251590398708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5919026616009082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.786691453787365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49257639506940365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3863775037034122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041011849662216715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09027599006633288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.164720714638981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09706676332123942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10448976231422313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8064818009486423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9939179041392955, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4295029605575743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17821437614510993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.412237950805126, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3879122446365961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4643067479205336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8416965215454417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46945778149680534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460115723022338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.59684683985402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6535953330218965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5165531859625245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7034732124391088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4361380526037884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5685124582195161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5490683963175045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.670585552578871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8429376735373938, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.045213729396809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2770506766272454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.273148437603272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18657841667083752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.71021409564919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8978086212018768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09027599006633288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7017997281362258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6445368735418936, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10644494667673088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5685124582195161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1336884002614833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5755540132795017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6067054906472253, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.311492845344559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6042495120320901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.571102653790509, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7096526155228098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7310383480632967, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.375966114801348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6290787820774907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5685124582195161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.190268961889713, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9545130907544295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1780179493877005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.193005799802941, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26212017436668844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8693945141920104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1427307337670563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389328501906729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5553643081179884, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29753411339705327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9067963420726917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1573200850760541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16832190968432126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33912131676196844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3655079865583755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0068060916616983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7099761173313023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0652123563837918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.10722303656526719, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49257639506940365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3863775037034122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4478276540907116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.507110771121284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0656225191019497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08375827153901383, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7848833024726563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4786907807925844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.975355245579501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09027599006633288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7017997281362258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.137671498739869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6445368735418936, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09706676332123942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5490683963175045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.180963824927022, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9939179041392955, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17209935794482728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16598259692033124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04675977059286596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36045660889867226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7014057339301212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5912943339238856, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8686711442816477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4546148021130723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.17389587710933, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.781039707958447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2573702875694487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8635258085249063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4753048673689384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11102908212905738, enabled: true}
  - id: 10062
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6253160964682967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8058487877719169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35656758167535807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.084473144039559, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9286678819435386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18064680091628738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.352793060502723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.937577042141449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22842252708417488, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2770506766272454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5469134475734518, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8978086212018768, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15751957897143382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8058487877719169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6493644582022755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0267112861790224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041011849662216715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20037638791478965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9991342063887012, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.670585552578871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39863272523043297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8693945141920104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.26991391878493937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.037981965558575304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3465825618697398, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0217443223256515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.31656575483170424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022512787751793162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.872508921079162, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35656758167535807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14355961287648178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12120577654773554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3651006731758992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5505962531342941, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13025822151401645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2782059218384767, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5780066551153863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023349366189489018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48757051854551603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0795727474943084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389328501906729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1843417017818898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09027599006633288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08375827153901383, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.3810155573607243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9042943685203279, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.29912940681746014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8355877119885796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.22027986305599778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9252293818917315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4257143807272064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6116222385700429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5108721997226032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39842341636336254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6190549613862562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6992278820945339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8911138197313588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10781226136185817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9637804601789388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7926332734790766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20037638791478965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.021560781149532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7204280370856102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5601829136288565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7389328501906729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41164861448081624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44522698409157824, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5861366879145455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8130875333216436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2697868300276807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08375827153901383, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47046848554491216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0694237455400566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41393770020243836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0452972380362766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7439781906151772, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.608586206948502, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.026806337607475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0550987642168022, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6448006035175712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0657631056075596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3140986315711108, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3651738510226081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8084601455838294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0267112861790224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.032755483990699025, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16832190968432126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9356353642677316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2619002168209532, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24952536192003405, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25126059033551695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9706722490684636, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.842998903150569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20252617848304036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26212017436668844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8693945141920104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5366660288791696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6944523337529842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5213387675161191, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03722359793939345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28493190653834644, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7460115723022338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4019769017985722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.672638126284364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.322295148858527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8899505354217898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9999573099993408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14355961287648178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.441654977906018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5122006763139455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15638335168166595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.708526676150128, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8429376735373938, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4379366933703036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.023349366189489018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3001853876868723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4643067479205336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10822476690251312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2931061763116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7664463672872882, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.300550014285985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5685124582195161, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5391142331338628, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6703551513890695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40358432184757076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.670585552578871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9939179041392955, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4193956402618666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.028724143428614846, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090608363456557, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8429376735373938, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5780066551153863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07883567200730326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.413252207309973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7077772516025422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24334156882808322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5698438235063874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4717255213681927, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06356499299346252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.049437252438684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14355961287648178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03021597580131946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09513646792804786, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.56392028336142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5167140463066473, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09706676332123942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.035637091335168014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5490683963175045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1705043542984198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6534291372644349, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8064818009486423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5937024928464396, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.709890903269761, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5654105898841593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35388746876389016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331206424259991, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7413995460175615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7735238876973662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1307941538893616, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023869478939130384, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.110759539541664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.14098718600498, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4147049154144623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.022512787751793162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6767359288936807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008369406423355541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0467440933336292, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33912131676196844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3655079865583755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26331104292085683, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04975172135221809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6699793893602347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9162492433553077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48913460744192344, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2627164280420822, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3716583468156978, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.311492845344559, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.821667201173546, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6491033990507042, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8693945141920104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14355961287648178, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0511201718181216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4210404410113799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18176522122581074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5525751901967695, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09097995307989698, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3014897147504886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1539801944984278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3687621443887108, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16585896994960925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.515592213318401, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7059193125852103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.76437410709975, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3268900491993063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.042734445416481304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3863775037034122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0873972708162238, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02666923622456807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09027599006633288, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.280714752191468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.615103628216168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08375827153901383, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.164035698083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0267112861790224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.041011849662216715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20037638791478965, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7837309263993248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.670585552578871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3879122446365961, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4643067479205336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25358330877691665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38849960404926254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.529712799451292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5780066551153863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18470722100758136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16408766610663822, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.786691453787365, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.46866050326132164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25126059033551695, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332725285964379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.783422629298046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12873588552530846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6483558003944305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1267874002748488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1522429127780627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6907637000461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.514807179963139, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850879751144715, enabled: true}
species:
  - id: 0
    best_fitness: 1.6898265817498626
    last_improved: 2
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9980
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.408817275135642, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.33725454281307116, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.05209964131513764, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5750509684177156, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.049922498410187, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.11759521416762543, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.13405547146115304, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.31269495343689013, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9236278462070027, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.195323657875151, enabled: true}
champion:
  fitness: 1.6898265817498626
  generation: 2
  genome:
    id: 253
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2195338464060699, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9611293692067959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.47555890535398304, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3055757792406868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
history:
  - [0, 0.5793514438596319, 0.024081389075384735, 0.10558124359662925, 0, 41, 1, 6, 10, 0]
  - [1, 0.5793514438596319, 0.08836850670169723, 0.1894048780443022, 0, 100, 1, 6, 10, 0]
  - [2, 1.6898265817498626, 0.16744598231014404, 0.3099020535373438, 0, 253, 1, 6, 10, 0]
  - [3, 1.6898265817498626, 0.24991764747796835, 0.3464840185946002, 0, 300, 1, 6, 10, 0]
  - [4, 1.6898265817498626, 0.2965160867157971, 0.4333370561834582, 0, 400, 1, 6, 10, 0]
  - [5, 1.6898265817498626, 0.38073458509027797, 0.4658493761571742, 0, 500, 1, 6, 10, 0]
  - [6, 1.6898265817498626, 0.43215556755758755, 0.41340150492766314, 0, 600, 1, 6, 10, 0]
  - [7, 1.6898265817498626, 0.48988432490426315, 0.45073160199280626, 0, 700, 1, 6, 10, 0]
  - [8, 1.6898265817498626, 0.6383556393450244, 0.5088656897047238, 0, 800, 1, 6, 10, 0]
  - [9, 1.6898265817498626, 0.6495555869700828, 0.538943666636242, 0, 900, 1, 6, 10, 0]
  - [10, 1.6898265817498626, 0.5257869622252934, 0.5147729391557774, 0, 1000, 1, 6, 10, 0]
  - [11, 1.6898265817498626, 0.6968751781831011, 0.5485726037986824, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 1.6898265817498626, 0.6119846850813618, 0.5230240224328857, 0, 1200, 1, 6, 10.01, 0.01]
  - [13, 1.6898265817498626, 0.6018115178087006, 0.5341648214079308, 0, 1300, 2, 6, 10, 0]
  - [14, 1.6898265817498626, 0.6628606352189164, 0.5008256570591755, 0, 1400, 1, 6, 10, 0]
  - [15, 1.6898265817498626, 0.5246516768765139, 0.485677098658996, 0, 1500, 1, 6, 10, 0]
  - [16, 1.6898265817498626, 0.658399091788906, 0.5164369194294941, 0, 1600, 1, 6, 10, 0]
  - [17, 1.6898265817498626, 0.7275930141939105, 0.5734835521507281, 0, 1700, 2, 6, 10, 0]
  - [18, 1.6898265817498626, 0.8426787864719403, 0.5584783500656912, 0, 1800, 1, 6, 10, 0]
  - [19, 1.6898265817498626, 0.6052726873662982, 0.57657202732625, 0, 1900, 1, 6, 10.01, 0.01]
  - [20, 1.6898265817498626, 0.6355698363720927, 0.5938422663801983, 0, 2000, 1, 6, 10, 0]
  - [21, 1.6898265817498626, 0.6970656251167102, 0.6077757236741974, 0, 2100, 1, 6, 10, 0]
  - [22, 1.6898265817498626, 0.7318909871436652, 0.6168721080924735, 0, 2200, 1, 6, 10, 0]
  - [23, 1.6898265817498626, 0.6773025221893099, 0.5616482693227126, 0, 2300, 2, 6, 10, 0]
  - [24, 1.6898265817498626, 0.6265722880208168, 0.536835728630141, 0, 2400, 1, 6, 10, 0]
  - [25, 1.6898265817498626, 0.6917250427559591, 0.6173765308320756, 0, 2500, 1, 6, 10, 0]
  - [26, 1.6898265817498626, 0.7166642174793165, 0.665602592215602, 0, 2600, 1, 6, 10.01, 0.01]
  - [27, 1.6898265817498626, 0.8205284773622984, 0.6515543743741071, 0, 2700, 2, 6, 10, 0]
  - [28, 1.6898265817498626, 0.9537940702136334, 0.6321286222993268, 0, 2800, 1, 6, 10, 0]
  - [29, 1.6898265817498626, 0.695636338912427, 0.5578769184012331, 0, 2900, 2, 6, 10, 0]
  - [30, 1.6898265817498626, 0.8575647313726934, 0.6564984661825745, 0, 3000, 1, 6, 10, 0]
  - [31, 1.6898265817498626, 0.6560189982775999, 0.5941004138010662, 0, 3100, 2, 6, 10, 0]
  - [32, 1.6898265817498626, 0.7318720433219343, 0.6592188437375673, 0, 3200, 3, 6, 10.01, 0.01]
  - [33, 1.6898265817498626, 0.9089324486718634, 0.6663449930734009, 0, 3300, 1, 6, 10, 0]
  - [34, 1.6898265817498626, 0.8925639005681866, 0.6342167839710161, 0, 3400, 2, 6, 10, 0]
  - [35, 1.6898265817498626, 0.7787430850960442, 0.6275358986417396, 0, 3500, 2, 6, 10, 0]
  - [36, 1.6898265817498626, 0.9299392537694715, 0.6452670516131052, 0, 3600, 1, 6, 10, 0]
  - [37, 1.6898265817498626, 1.036302824851808, 0.6917403869273118, 0, 3700, 1, 6, 10, 0]
  - [38, 1.6898265817498626, 0.9027529004859778, 0.6046398357537567, 0, 3800, 1, 6, 10, 0]
  - [39, 1.6898265817498626, 0.974746522214954, 0.638269158908557, 0, 3900, 1, 6, 10, 0]
  - [40, 1.6898265817498626, 0.8749456267105589, 0.6487950863113653, 0, 4000, 1, 6, 10, 0]
  - [41, 1.6898265817498626, 0.8584341391686601, 0.6857722609450495, 0, 4100, 1, 6, 10, 0]
  - [42, 1.6898265817498626, 0.9354460316698325, 0.6708462950771544, 0, 4200, 1, 6, 10, 0]
  - [43, 1.6898265817498626, 0.8898874274669761, 0.6574697095787236, 0, 4300, 1, 6, 10, 0]
  - [44, 1.6898265817498626, 0.7377709987536263, 0.6133517312820541, 0, 4400, 1, 6, 10, 0]
  - [45, 1.6898265817498626, 0.8526992773473597, 0.6759053659367926, 0, 4500, 1, 6, 10.01, 0.01]
  - [46, 1.6898265817498626, 0.6356925964808066, 0.6056206283690253, 0, 4600, 1, 6, 10, 0]
  - [47, 1.6898265817498626, 0.781303650171219, 0.6605261573110004, 0, 4700, 1, 6, 10, 0]
  - [48, 1.6898265817498626, 0.789099279805297, 0.6539262964537186, 0, 4800, 1, 6, 10, 0]
  - [49, 1.6898265817498626, 0.8406867973492089, 0.64470473059154, 0, 4900, 1, 6, 10, 0]
  - [50, 1.6898265817498626, 0.7577485861820107, 0.604843929573356, 0, 5000, 1, 6, 10, 0]
  - [51, 1.6898265817498626, 0.9108259238697275, 0.6336008378630704, 0, 5100, 1, 6, 10, 0]
  - [52, 1.6898265817498626, 0.9148078595895552, 0.6508659809664125, 0, 5200, 1, 6, 10, 0]
  - [53, 1.6898265817498626, 0.7713683028523985, 0.6482136179482305, 0, 5300, 1, 6, 10, 0]
  - [54, 1.6898265817498626, 0.8382419861666386, 0.647892907178671, 0, 5400, 1, 6, 10, 0]
  - [55, 1.6898265817498626, 0.7286836216650024, 0.6555781146796744, 0, 5500, 1, 6, 10, 0]
  - [56, 1.6898265817498626, 0.8024494125763352, 0.624803871269015, 0, 5600, 1, 6, 10, 0]
  - [57, 1.6898265817498626, 0.7725904143747059, 0.6415793560421015, 0, 5700, 2, 6, 10, 0]
  - [58, 1.6898265817498626, 0.5470452346449369, 0.4755212687269847, 0, 5800, 2, 6, 10, 0]
  - [59, 1.6898265817498626, 0.5010278859692756, 0.49708560404275826, 0, 5900, 2, 6, 10, 0]
  - [60, 1.6898265817498626, 0.6982581155829541, 0.5126966654326539, 0, 6000, 2, 6, 10, 0]
  - [61, 1.6898265817498626, 0.6819435231416148, 0.5800528545138824, 0, 6100, 2, 6, 10, 0]
  - [62, 1.6898265817498626, 0.6685901460227776, 0.5795511446265632, 0, 6200, 1, 6, 10, 0]
  - [63, 1.6898265817498626, 0.7052750971471303, 0.6364890554748546, 0, 6300, 1, 6, 10, 0]
  - [64, 1.6898265817498626, 0.7770732085233706, 0.6327012807545819, 0, 6400, 1, 6, 10, 0]
  - [65, 1.6898265817498626, 0.8432484419754782, 0.6394589099649032, 0, 6500, 2, 6, 10, 0]
  - [66, 1.6898265817498626, 0.7253320138292955, 0.5796887579025166, 0, 6600, 1, 6, 10, 0]
  - [67, 1.6898265817498626, 0.8751858225106127, 0.6016546241726202, 0, 6700, 1, 6, 10, 0]
  - [68, 1.6898265817498626, 0.790333962462176, 0.5935132648890038, 0, 6800, 1, 6, 10, 0]
  - [69, 1.6898265817498626, 0.770376577715322, 0.6364366417315641, 0, 6900, 1, 6, 10, 0]
  - [70, 1.6898265817498626, 0.7976987720675147, 0.6243375226416216, 0, 7000, 1, 6, 10, 0]
  - [71, 1.6898265817498626, 0.8814856195922007, 0.623149132848273, 0, 7100, 1, 6, 10, 0]
  - [72, 1.6898265817498626, 0.9770804493449922, 0.6756505301819112, 0, 7200, 1, 6, 10, 0]
  - [73, 1.6898265817498626, 0.9477179542889302, 0.7063184432966775, 0, 7300, 1, 6, 10, 0]
  - [74, 1.6898265817498626, 0.9149315974003209, 0.6505135618325489, 0, 7400, 1, 6, 10, 0]
  - [75, 1.6898265817498626, 0.8273251223750583, 0.6359749254774542, 0, 7500, 1, 6, 10.01, 0.01]
  - [76, 1.6898265817498626, 0.7623137425164863, 0.6417202262480999, 0, 7600, 1, 6, 10, 0]
  - [77, 1.6898265817498626, 0.7940641464878914, 0.6515767408800582, 0, 7700, 1, 6, 10, 0]
  - [78, 1.6898265817498626, 0.8893246565260614, 0.6475032449592972, 0, 7800, 1, 6, 10, 0]
  - [79, 1.6898265817498626, 0.8149063396199372, 0.6410561166491966, 0, 7900, 1, 6, 10, 0]
  - [80, 1.6898265817498626, 0.8528179095777094, 0.6886953733721182, 0, 8000, 1, 6, 10, 0]
  - [81, 1.6898265817498626, 0.7288654723330654, 0.6184395985496889, 0, 8100, 1, 6, 10, 0]
  - [82, 1.6898265817498626, 0.8056680641518225, 0.6476416333693651, 0, 8200, 1, 6, 10.01, 0.01]
  - [83, 1.6898265817498626, 0.8038772178583868, 0.641622930021525, 0, 8300, 2, 6, 10, 0]
  - [84, 1.6898265817498626, 0.9927672478693261, 0.7224428047688173, 0, 8400, 2, 6, 10, 0]
  - [85, 1.6898265817498626, 0.7688276396953085, 0.6888932652521229, 0, 8500, 2, 6, 10, 0]
  - [86, 1.6898265817498626, 0.9943902190079555, 0.7029361077228159, 0, 8600, 2, 6, 10, 0]
  - [87, 1.6898265817498626, 0.740832611156517, 0.6636318861271036, 0, 8700, 2, 6, 10, 0]
  - [88, 1.6898265817498626, 0.7117170933078305, 0.5586094080074355, 0, 8800, 2, 6, 10, 0]
  - [89, 1.6898265817498626, 0.8601725616211274, 0.5897107295225623, 0, 8900, 2, 6, 10, 0]
  - [90, 1.6898265817498626, 0.8280167224859234, 0.6665795711584569, 0, 9000, 2, 6, 10, 0]
  - [91, 1.6898265817498626, 0.8524960850328109, 0.667184501470592, 0, 9100, 2, 6, 10, 0]
  - [92, 1.6898265817498626, 0.7283461429470539, 0.628619893173547, 0, 9200, 2, 6, 10, 0]
  - [93, 1.6898265817498626, 0.7468815063314526, 0.6132943591143284, 0, 9300, 2, 6, 10, 0]
  - [94, 1.6898265817498626, 0.8114619210939895, 0.6234462096434636, 0, 9400, 2, 6, 10.01, 0.01]
  - [95, 1.6898265817498626, 0.8447065020105164, 0.6562440426303184, 0, 9500, 2, 6, 10, 0]
  - [96, 1.6898265817498626, 0.8160773017851005, 0.6656510731083916, 0, 9600, 2, 6, 10, 0]
  - [97, 1.6898265817498626, 0.8400973272445799, 0.7476205930299068, 0, 9700, 2, 6, 10, 0]
  - [98, 1.6898265817498626, 0.7333601126073934, 0.6548961041257246, 0, 9800, 1, 6, 10, 0]
  - [99, 1.6898265817498626, 0.6566183698406033, 0.6332232412913443, 0, 9900, 1, 6, 10, 0]
# checksum 2aadbb44b99076c0
